// The decomposed step against the one-process step (docs/engine.md "Domain
// decomposition"): run under `mpirun -np R`, every rank steps its slab of a specimen
// and rank 0 also steps the whole specimen alone; the state hashes must be equal —
// bit for bit, for R = 1, 2, 3, 4 ranks and any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/core/random.hpp"
#include "sandwall/distributed/communicator.hpp"
#include "sandwall/distributed/world_part.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {
namespace {

const Communicator* ranks = nullptr;

// Spheres on a jittered lattice thrown at the x− wall (1 m/s, gravity along −x): they
// cross every slab cut many times over, collide, and bounce, so that ownership, ghosts
// and every contact history travel between ranks. The box is periodic along z (as the
// shear box is), so pairs across the period cross ranks too; a servo holds the x+ wall
// at a force from the walls' sums over every rank.
World thrown_specimen() {
  World w;
  Material sand;  // Table 1, rolling resistance on
  w.add_material(sand);
  const WallSurface rough;  // μ_w = 18°, rolling resistance on
  const Vec3 lo{0.0, 0.0, 0.0}, hi{20e-3, 12e-3, 8e-3};
  w.add_wall(make_plane_wall("x-", lo, {1, 0, 0}, rough));
  w.add_wall(make_plane_wall("x+", hi, {-1, 0, 0}, rough));
  w.add_wall(make_plane_wall("y-", lo, {0, 1, 0}, rough));
  w.add_wall(make_plane_wall("y+", hi, {0, -1, 0}, rough));
  w.domain = {lo, hi, {false, false, true}};
  w.settings.gravity = {-50.0, 0.0, 0.0};
  Random random(7);
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 7; ++k) {
        const Vec3 at{(i + 0.6) * 1.2e-3, (j + 0.55) * 1.15e-3, (k + 0.5) * 8e-3 / 7};
        const std::size_t s = w.add_sphere(at, random.uniform(0.35e-3, 0.5e-3));
        w.particles.velocity[s] = {-1.0 + random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3),
                                   random.uniform(-0.3, 0.3)};
        w.particles.angular_velocity[s] = {random.uniform(-50.0, 50.0), 0.0, random.uniform(-50.0, 50.0)};
      }
  // Holds the x+ wall's normal force near 0.05 N: a controller on the reduced sums.
  w.controllers.push_back([](World& world) {
    Wall& right = world.walls[1];
    right.velocity = {1e-1 * (std::abs(right.force.x) - 0.05), 0.0, 0.0};
  });
  w.sort_spatially();
  return w;
}

// The thrown specimen, stronger gravity (2,000 m/s²), 8,000 steps in one process:
// packed against the x− wall, ~1,500 touching pairs and ~140 wall contacts with
// their histories, still settling (a rebuild every ~30 steps).
World packing_setup() {
  World w = thrown_specimen();
  w.settings.gravity = {-2000.0, 0.0, 0.0};
  return w;
}

World packed_specimen() {
  World w = packing_setup();
  w.run(8000);
  return w;
}

struct Outcome {
  std::uint64_t hash = 0;
  std::uint64_t rebuilds = 0;
  double time_step = 0.0;
};

constexpr std::uint64_t kSteps = 3000;

TEST(Decomposition, SlabsGiveTheSameBitsAsOneProcess) {
  // Rank 0: the whole specimen alone, no exchange.
  Outcome alone;
  if (ranks->rank() == 0) {
    World whole = thrown_specimen();
    whole.run(kSteps);
    alone = {whole.state_hash(), whole.rebuild_count(), whole.time_step()};
  }
  const World template_world = thrown_specimen();
  std::unique_ptr<WorldPart> part = split_world(template_world, *ranks);
  const std::vector<std::uint32_t> owned_at_start = part->exchange->global_index();
  part->world.run(kSteps);
  const std::uint64_t hash = part->exchange->state_hash(part->world);

  // The test exercises what it claims: spheres changed ranks, and many rebuilds ran.
  std::vector<std::uint32_t> owned_now;
  for (std::size_t i = 0; i < part->world.particles.size(); ++i)
    if (part->exchange->owns(static_cast<std::uint32_t>(i))) owned_now.push_back(part->exchange->global_index()[i]);
  std::uint64_t arrived = 0;
  for (std::uint32_t g : owned_now)
    arrived += std::binary_search(owned_at_start.begin(), owned_at_start.end(), g) ? 0 : 1;
  const std::uint64_t migrated = ranks->sum(arrived);
  if (ranks->size() > 1) {
    EXPECT_GT(migrated, 50u) << "too few spheres changed rank to test migration";
  }
  if (ranks->rank() == 0) {
    std::printf("%d ranks: %llu rebuilds, %llu spheres changed rank, hash %016llx\n", ranks->size(),
                static_cast<unsigned long long>(alone.rebuilds), static_cast<unsigned long long>(migrated),
                static_cast<unsigned long long>(hash));
    EXPECT_GT(alone.rebuilds, 20u);
    EXPECT_EQ(part->world.rebuild_count(), alone.rebuilds);
    EXPECT_EQ(part->world.time_step(), alone.time_step);
    EXPECT_EQ(hash, alone.hash) << "ranks: " << ranks->size() << ", spheres that changed rank: " << migrated;
  }
}

TEST(Decomposition, WallSumsAreTheWholeSpecimensOnEveryRank) {
  World whole = thrown_specimen();
  std::unique_ptr<WorldPart> part = split_world(whole, *ranks);
  part->world.run(500);
  double fx = 0.0;
  if (ranks->rank() == 0) {
    whole.run(500);
    fx = whole.walls[0].force.x;
  }
  // Every rank holds the same sums (the controller reads them on each), and rank 0's
  // equal the whole specimen's.
  const double mine = part->world.walls[0].force.x;
  EXPECT_EQ(ranks->max(mine), ranks->min(mine));
  if (ranks->rank() == 0) {
    EXPECT_EQ(mine, fx);
  }
  EXPECT_GT(ranks->max(std::abs(mine)), 0.0) << "no sphere reached the x− wall";
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The whole specimen loaded from `path` on every rank, cut into this run's slabs,
// stepped `steps` more: the whole state hash.
std::uint64_t resumed_on_ranks(const std::string& path, std::uint64_t steps) {
  World loaded = packing_setup();
  loaded.load_state(path);
  std::unique_ptr<WorldPart> part = split_world(loaded, *ranks);
  part->world.run(steps);
  return part->exchange->state_hash(part->world);
}

// Where the runs on 1–4 ranks leave their states for each other (ctest sets it;
// the runs are ordered, the directory emptied first), or none.
std::string state_directory() {
  const char* dir = std::getenv("SANDWALL_TEST_STATE_DIR");
  return dir ? dir : "";
}

// Steps from the packed specimen to the saved state, and on to the end.
constexpr std::uint64_t kSavedAt = 1000, kResumedSteps = 1000;

// The packed specimen, cut mid-run into slabs (split_world of a prepared World),
// steps on, is put together and saved; that state file is the one process's at
// the same step, byte for byte, and resumes — on this many ranks, on one process,
// and on the rank counts of the runs before this one — where the uninterrupted run
// ends.
TEST(Decomposition, AStateSavedOnRanksIsTheOneProcessStateByteForByte) {
  const World packed = packed_specimen();
  const std::string dir = state_directory();
  const std::string stem = dir.empty() ? std::string("decomposition_test") : dir + "/thrown";
  const std::string alone_path = stem + "_alone_" + std::to_string(ranks->size()) + ".state";
  const std::string united_path = stem + "_on_" + std::to_string(ranks->size()) + "_ranks.state";
  std::uint64_t uninterrupted = 0;
  if (ranks->rank() == 0) {
    if (!dir.empty()) std::filesystem::create_directories(dir);
    World whole = packed;
    whole.run(kSavedAt);
    // What the state holds is what the test checks travels: contacts with history.
    EXPECT_GT(whole.contact_count(), 1000u);
    EXPECT_GT(whole.wall_contacts.touching_count(), 100u);
    whole.save_state(alone_path);
    const std::uint64_t rebuilds = whole.rebuild_count();
    whole.run(kResumedSteps);
    EXPECT_GT(whole.rebuild_count(), rebuilds + 10) << "the resumed run should rebuild, and migrate spheres";
    uninterrupted = whole.state_hash();
  }
  std::unique_ptr<WorldPart> part = split_world(packed, *ranks);
  part->world.run(kSavedAt);
  const World united = unite_world(*part);
  EXPECT_EQ(united.state_hash(), part->exchange->state_hash(part->world));
  if (ranks->rank() == 0) united.save_state(united_path);
  ranks->barrier();
  if (ranks->rank() == 0) {
    const std::string alone = file_bytes(alone_path), whole = file_bytes(united_path);
    EXPECT_GT(alone.size(), 100000u);
    EXPECT_TRUE(alone == whole) << "the state put together from " << ranks->size()
                                << " ranks is not the one process's file (" << whole.size() << " against "
                                << alone.size() << " bytes)";
  }

  // The decomposed run goes on as it was, and the saved state resumes on this many
  // ranks and on one process: all three end where the uninterrupted run ends.
  part->world.run(kResumedSteps);
  const std::uint64_t continued = part->exchange->state_hash(part->world);
  const std::uint64_t resumed = resumed_on_ranks(united_path, kResumedSteps);
  if (ranks->rank() == 0) {
    World alone = packing_setup();
    alone.load_state(united_path);
    alone.run(kResumedSteps);
    EXPECT_EQ(continued, uninterrupted);
    EXPECT_EQ(resumed, uninterrupted) << "saved and resumed on " << ranks->size() << " ranks";
    EXPECT_EQ(alone.state_hash(), uninterrupted) << "saved on " << ranks->size() << " ranks, resumed on one process";
  }
  ranks->barrier();
  if (ranks->rank() == 0 && dir.empty()) std::remove(united_path.c_str());
  if (ranks->rank() == 0) std::remove(alone_path.c_str());

  // The states the runs on other rank counts saved before this one (ctest runs them
  // in order), resumed on this one.
  if (dir.empty()) return;
  int resumed_counts = 0;
  for (int saved_on = 1; saved_on <= 4; ++saved_on) {
    if (saved_on == ranks->size()) continue;
    const std::string path = stem + "_on_" + std::to_string(saved_on) + "_ranks.state";
    if (!std::ifstream(path)) continue;
    const std::uint64_t h = resumed_on_ranks(path, kResumedSteps);
    ++resumed_counts;
    if (ranks->rank() == 0) {
      EXPECT_EQ(h, uninterrupted) << "saved on " << saved_on << " ranks, resumed on " << ranks->size();
    }
  }
  if (ranks->rank() == 0) std::printf("resumed the states of %d other rank counts\n", resumed_counts);
}

// The measures a record reads of a part (analysis/balance.hpp) are the whole
// specimen's, to the bit, on every rank: the unbalanced force ratio's sums run in one
// process's order, the counts are summed over the ranks.
TEST(Decomposition, RecordedMeasuresOfAPartAreTheWholeSpecimens) {
  const World packed = packed_specimen();
  std::unique_ptr<WorldPart> part = split_world(packed, *ranks);
  part->world.run(500);
  const double ratio = unbalanced_force_ratio(part->world);
  const double coordination = coordination_number(part->world);
  const std::size_t spheres = sphere_count(part->world);
  EXPECT_EQ(ranks->max(ratio), ranks->min(ratio));
  if (ranks->rank() == 0) {
    World whole = packed;
    whole.run(500);
    EXPECT_GT(whole.contact_count(), 1000u);
    EXPECT_EQ(ratio, unbalanced_force_ratio(whole));
    EXPECT_EQ(coordination, coordination_number(whole));
    EXPECT_EQ(spheres, whole.particles.size());
  }
}

}  // namespace
}  // namespace sandwall

int main(int argc, char** argv) {
  sandwall::Communicator comm(argc, argv);
  sandwall::ranks = &comm;
  ::testing::InitGoogleTest(&argc, argv);
  // One report, from rank 0; every rank's failures still set its exit status.
  if (comm.rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
