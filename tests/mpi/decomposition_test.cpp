// The decomposed step against the one-process step (docs/engine.md "Domain
// decomposition"): run under `mpirun -np R`, every rank steps its slab of a specimen
// and rank 0 also steps the whole specimen alone; the state hashes must be equal —
// bit for bit, for R = 1, 2, 3, 4 ranks and any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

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
