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
#include "sandwall/particles/clump_shapes.hpp"
#include "sandwall/world/largest_overlap.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {
namespace {

const Communicator* ranks = nullptr;

// Spheres on a jittered lattice thrown at the x− wall (1 m/s, gravity along −x): they
// cross every slab cut many times over, collide, and bounce, so that ownership, ghosts
// and every contact history travel between ranks. The box is periodic along z (as the
// shear box is), so pairs across the period cross ranks too; a servo holds the x+ wall
// at a force from the walls' sums over every rank.
// The box the specimens below are thrown in: 20 × 12 × 8 mm, walls across x and y,
// periodic along z, gravity along −x; Table 1's material and the walls' (μ_w = 18°),
// with or without rolling resistance at both.
World thrown_box(bool rolling) {
  World w;
  Material sand;
  sand.rolling = rolling;
  w.add_material(sand);
  WallSurface rough;
  rough.rolling = rolling;
  const Vec3 lo{0.0, 0.0, 0.0}, hi{20e-3, 12e-3, 8e-3};
  w.add_wall(make_plane_wall("x-", lo, {1, 0, 0}, rough));
  w.add_wall(make_plane_wall("x+", hi, {-1, 0, 0}, rough));
  w.add_wall(make_plane_wall("y-", lo, {0, 1, 0}, rough));
  w.add_wall(make_plane_wall("y+", hi, {0, -1, 0}, rough));
  w.domain = {lo, hi, {false, false, true}};
  w.settings.gravity = {-50.0, 0.0, 0.0};
  return w;
}

// Holds the x+ wall's normal force near 0.05 N: a controller on the reduced sums.
void hold_right_wall(World& w) {
  w.controllers.push_back([](World& world) {
    Wall& right = world.walls[1];
    right.velocity = {1e-1 * (std::abs(right.force.x) - 0.05), 0.0, 0.0};
  });
}

World thrown_specimen() {
  World w = thrown_box(true);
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
  hold_right_wall(w);
  w.sort_spatially();
  return w;
}

// The thrown specimen's box with rigid clumps instead (the built-in two-sphere
// shape, α = 1.5, equivalent diameters 0.7–0.85 mm), turned at random, thrown and
// spinning: a body's members lie on both sides of a cut, bodies change rank with all
// their members, and a rank holds members of bodies it does not own as ghosts.
World thrown_clumps() {
  World w = thrown_box(false);  // rolling resistance off, as clumps usually have it
  const std::uint32_t shape = w.add_clump_template(unit_clump_template(builtin_clump_members("clump2", 1.5)));
  Random random(11);
  for (int i = 0; i < 14; ++i)
    for (int j = 0; j < 9; ++j)
      for (int k = 0; k < 6; ++k) {
        const Vec3 at{(i + 0.6) * 1.35e-3, (j + 0.6) * 1.28e-3, (k + 0.5) * 8e-3 / 6};
        const Vec3 turn{random.uniform(-3.0, 3.0), random.uniform(-3.0, 3.0), random.uniform(-3.0, 3.0)};
        const std::size_t b = w.add_clump(shape, at, rotated(Quaternion{}, turn), 0, random.uniform(0.7e-3, 0.85e-3));
        w.clumps.velocity[b] = {-1.0 + random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3)};
        const double spin = 50.0 * w.clumps.inertia[b][1];  // ~50 rad/s
        w.clumps.angular_momentum[b] = {random.uniform(-spin, spin), random.uniform(-spin, spin),
                                        random.uniform(-spin, spin)};
      }
  hold_right_wall(w);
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

// The clumps likewise, 12,000 steps (they start farther from the wall, at a smaller
// time step): ~1,200 touching pairs and ~210 wall contacts, still settling; then
// sorted again.
World clump_packing_setup() {
  World w = thrown_clumps();
  w.settings.gravity = {-2000.0, 0.0, 0.0};
  return w;
}

World packed_clumps() {
  World w = clump_packing_setup();
  w.run(12000);
  // Sorted again, as a lab test does when its grains have moved: pairs that turn
  // have their histories reversed, and must not leave −0 in the columns the law does
  // not use (which parts of other lengths then treat otherwise).
  w.sort_spatially();
  return w;
}

struct Outcome {
  std::uint64_t hash = 0;
  std::uint64_t rebuilds = 0;
  double time_step = 0.0;
};

constexpr std::uint64_t kSteps = 3000;

// Steps the specimen `make` gives `steps` in one process (rank 0) and in slabs on
// every rank: the same state hash, rebuilds and time step; the test exercises what it
// claims — spheres (and bodies) changed ranks, many rebuilds ran, and the grains
// reached the wall and one another (more than `contacts` touching pairs at the end).
void same_bits_as_one_process(World (*make)(), std::uint64_t steps, std::size_t contacts) {
  Outcome alone;
  std::size_t touching = 0;
  if (ranks->rank() == 0) {
    World whole = make();
    whole.run(steps);
    alone = {whole.state_hash(), whole.rebuild_count(), whole.time_step()};
    touching = whole.contact_count();
  }
  const World template_world = make();
  std::unique_ptr<WorldPart> part = split_world(template_world, *ranks);
  const std::vector<std::uint32_t> owned_at_start = part->exchange->global_index();
  const std::vector<std::uint32_t> bodies_at_start = part->exchange->global_body();
  part->world.run(steps);
  const std::uint64_t hash = part->exchange->state_hash(part->world);

  std::vector<std::uint32_t> owned_now;
  for (std::size_t i = 0; i < part->world.particles.size(); ++i)
    if (part->exchange->owns(static_cast<std::uint32_t>(i))) owned_now.push_back(part->exchange->global_index()[i]);
  std::uint64_t arrived = 0, bodies_arrived = 0;
  for (std::uint32_t g : owned_now)
    arrived += std::binary_search(owned_at_start.begin(), owned_at_start.end(), g) ? 0 : 1;
  for (std::uint32_t b : part->exchange->global_body())
    bodies_arrived += std::binary_search(bodies_at_start.begin(), bodies_at_start.end(), b) ? 0 : 1;
  const std::uint64_t migrated = ranks->sum(arrived), bodies_migrated = ranks->sum(bodies_arrived);
  const bool clumps = !template_world.clumps.empty();
  if (ranks->size() > 1) {
    EXPECT_GT(migrated, 50u) << "too few spheres changed rank to test migration";
    if (clumps) {
      EXPECT_GT(bodies_migrated, 25u) << "too few bodies changed rank to test their migration";
    }
  }
  if (ranks->rank() == 0) {
    std::printf(
        "%d ranks%s: %llu rebuilds, %zu touching pairs, %llu spheres (%llu bodies) changed rank, hash %016llx\n",
        ranks->size(), clumps ? ", clumps" : "", static_cast<unsigned long long>(alone.rebuilds), touching,
        static_cast<unsigned long long>(migrated), static_cast<unsigned long long>(bodies_migrated),
        static_cast<unsigned long long>(hash));
    EXPECT_GT(alone.rebuilds, 20u);
    EXPECT_GT(touching, contacts);
    EXPECT_EQ(part->world.rebuild_count(), alone.rebuilds);
    EXPECT_EQ(part->world.time_step(), alone.time_step);
    EXPECT_EQ(hash, alone.hash) << "ranks: " << ranks->size() << ", spheres that changed rank: " << migrated;
  }
}

TEST(Decomposition, SlabsGiveTheSameBitsAsOneProcess) { same_bits_as_one_process(thrown_specimen, kSteps, 0); }

// A body is owned whole by one rank, its members ghosts elsewhere (docs/engine.md
// "Domain decomposition"): the bodies' angular momenta and orientations are in the hash.
// Under the packing's gravity, 10,000 steps: the bodies fall through the cuts, reach
// the wall and pack against it (~900 touching pairs).
TEST(Decomposition, ClumpsInSlabsGiveTheSameBitsAsOneProcess) {
  same_bits_as_one_process(clump_packing_setup, 10000, 500);
}

// Grains grown in place as a preparation grows them (scenarios/grain_growth.hpp): the
// packed specimen's grains shrunk to 0.9 of their radii and grown back over 3,000
// steps, set every 10 steps from each sphere's id, on the whole and on its parts —
// where a part sets its own spheres and its ghosts take their owners' radii (and a
// body's members their places). The same state hash, and the same largest overlap on
// every rank.
void grown_same_bits_as_one_process(const World& packed, std::size_t contacts) {
  constexpr std::uint64_t kGrowthSteps = 3000, kSetEvery = 10;
  std::vector<double> final_radius(packed.particles.size());  // by id
  for (std::size_t i = 0; i < final_radius.size(); ++i)
    final_radius[packed.particles.id[i]] = packed.particles.radius[i];
  const auto grow = [&](World& w) {
    std::vector<double> radius;
    for (std::uint64_t k = 0; k < kGrowthSteps; ++k) {
      if (k % kSetEvery == 0) {
        const double f = 0.9 + 0.1 * static_cast<double>(k) / kGrowthSteps;
        radius.resize(w.particles.size());  // a part's ghosts change at its rebuilds
        for (std::size_t i = 0; i < radius.size(); ++i) radius[i] = f * final_radius[w.particles.id[i]];
        w.set_radii(radius);
      }
      w.step();
    }
  };
  std::uint64_t alone = 0;
  double alone_overlap = 0.0;
  if (ranks->rank() == 0) {
    World whole = packed;
    grow(whole);
    alone = whole.state_hash();
    alone_overlap = largest_overlap_fraction(whole);
    EXPECT_GT(whole.contact_count(), contacts);
  }
  std::unique_ptr<WorldPart> part = split_world(packed, *ranks);
  grow(part->world);
  const std::uint64_t hash = part->exchange->state_hash(part->world);
  const double overlap = largest_overlap_fraction(part->world);
  EXPECT_EQ(ranks->max(overlap), ranks->min(overlap));
  if (ranks->rank() == 0) {
    EXPECT_EQ(hash, alone) << "grown on " << ranks->size() << " ranks";
    EXPECT_EQ(overlap, alone_overlap);
    EXPECT_GT(overlap, 0.0);
  }
}

TEST(Decomposition, GrainsGrownInSlabsAreTheOneProcessGrains) {
  grown_same_bits_as_one_process(packed_specimen(), 1000);
}

// The clumps, still settling, touch again in ~490 pairs by the end.
TEST(Decomposition, ClumpsGrownInSlabsAreTheOneProcessClumps) { grown_same_bits_as_one_process(packed_clumps(), 400); }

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

// The whole specimen loaded from `path` on every rank (into the World `setup` gives),
// cut into this run's slabs, stepped `steps` more: the whole state hash.
std::uint64_t resumed_on_ranks(const std::string& path, std::uint64_t steps, World (*setup)()) {
  World loaded = setup();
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
void state_saved_on_ranks_is_the_one_process_state(const World& packed, World (*setup)(), const std::string& name,
                                                   std::size_t contacts, std::size_t wall_contacts) {
  const std::string dir = state_directory();
  const std::string stem = dir.empty() ? "decomposition_test_" + name : dir + "/" + name;
  const std::string alone_path = stem + "_alone_" + std::to_string(ranks->size()) + ".state";
  const std::string united_path = stem + "_on_" + std::to_string(ranks->size()) + "_ranks.state";
  std::uint64_t uninterrupted = 0;
  if (ranks->rank() == 0) {
    if (!dir.empty()) std::filesystem::create_directories(dir);
    World whole = packed;
    whole.run(kSavedAt);
    // What the state holds is what the test checks travels: contacts with history.
    EXPECT_GT(whole.contact_count(), contacts);
    EXPECT_GT(whole.wall_contacts.touching_count(), wall_contacts);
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
  const std::uint64_t resumed = resumed_on_ranks(united_path, kResumedSteps, setup);
  if (ranks->rank() == 0) {
    World alone = setup();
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
    const std::uint64_t h = resumed_on_ranks(path, kResumedSteps, setup);
    ++resumed_counts;
    if (ranks->rank() == 0) {
      EXPECT_EQ(h, uninterrupted) << "saved on " << saved_on << " ranks, resumed on " << ranks->size();
    }
  }
  if (ranks->rank() == 0) std::printf("%s: resumed the states of %d other rank counts\n", name.c_str(), resumed_counts);
}

TEST(Decomposition, AStateSavedOnRanksIsTheOneProcessStateByteForByte) {
  state_saved_on_ranks_is_the_one_process_state(packed_specimen(), packing_setup, "thrown", 1000, 100);
}

// The same with clumps: the bodies travel into the whole and out of it again.
TEST(Decomposition, AStateOfClumpsSavedOnRanksIsTheOneProcessStateByteForByte) {
  state_saved_on_ranks_is_the_one_process_state(packed_clumps(), clump_packing_setup, "clumps", 1000, 100);
}

// The measures a record reads of a part (analysis/balance.hpp) are the whole
// specimen's, to the bit, on every rank: the unbalanced force ratio's sums run in one
// process's order, the counts are summed over the ranks.
void recorded_measures_are_the_whole_specimens(const World& packed, std::size_t contacts) {
  std::unique_ptr<WorldPart> part = split_world(packed, *ranks);
  part->world.run(500);
  const double ratio = unbalanced_force_ratio(part->world);
  const double coordination = coordination_number(part->world);
  const std::size_t spheres = sphere_count(part->world);
  EXPECT_EQ(ranks->max(ratio), ranks->min(ratio));
  if (ranks->rank() == 0) {
    World whole = packed;
    whole.run(500);
    EXPECT_GT(whole.contact_count(), contacts);
    EXPECT_EQ(ratio, unbalanced_force_ratio(whole));
    EXPECT_EQ(coordination, coordination_number(whole));
    EXPECT_EQ(spheres, whole.particles.size());
  }
}

TEST(Decomposition, RecordedMeasuresOfAPartAreTheWholeSpecimens) {
  recorded_measures_are_the_whole_specimens(packed_specimen(), 1000);
}

// With clumps a grain is a body: its resultant, one grain in the coordination number.
TEST(Decomposition, RecordedMeasuresOfAPartOfClumpsAreTheWholeSpecimens) {
  recorded_measures_are_the_whole_specimens(packed_clumps(), 1000);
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
