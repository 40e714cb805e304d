// The growth of grains in place (scenarios/grain_growth.hpp) in a box of fixed walls
// too small for the grains at their size: on schedule the growth presses them into
// each other; told to wait while an overlap is above a limit, it keeps the radii, the
// overlaps stay near the limit, and since fixed walls never make room it stops after
// max_steps steps of waiting with an error that says so.
#include "sandwall/scenarios/grain_growth.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/particles/random_placement.hpp"
#include "sandwall/world/largest_overlap.hpp"
#include "sandwall/world/world.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kBox = 5e-3;           // m, side of the walled, z-periodic box
constexpr std::uint64_t kSteps = 2000;  // of growth

// 300 grains at a solid fraction of 0.3, to grow by (0.75/0.3)^⅓ = 1.36 — to a solid
// fraction of 0.75, beyond any packing of spheres: the box is overfilled.
struct Overfilled {
  World world;
  GrainGrowth growth;
};

Overfilled overfilled_box() {
  Overfilled o;
  World& w = o.world;
  w.settings.threads = 1;
  w.add_material(table1());
  Random random(3);
  std::vector<double> radius(300);
  for (double& r : radius) r = random.uniform(0.25e-3, 0.35e-3);
  double solid = 0.0;
  for (double r : radius) solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double f = std::cbrt(0.3 * kBox * kBox * kBox / solid);
  std::vector<double> reduced(radius.size());
  for (std::size_t i = 0; i < radius.size(); ++i) reduced[i] = f * radius[i];
  const PlacementBox box{{0, 0, 0}, {kBox, kBox, kBox}, {false, false, true}, {}};
  const std::vector<Vec3> centre = place_randomly(reduced, box, random, "test");
  for (std::size_t i = 0; i < radius.size(); ++i) w.add_sphere(centre[i], reduced[i]);
  wall_in_cube(w, kBox);
  w.settings.skin = 0.05e-3;
  w.prepare();
  const double grown = std::cbrt(0.75 / 0.3);
  for (double& r : radius) r *= f * grown;
  o.growth = {radius, 1.0 / grown, false};
  return o;
}

}  // namespace

TEST(GrainGrowth, OnScheduleItPressesTheGrainsIntoEachOther) {
  Overfilled o = overfilled_box();
  double largest = 0.0;
  const std::uint64_t taken = grow_grains(
      o.world, o.growth, kSteps, 100, [&](std::uint64_t) { largest = largest_overlap_fraction(o.world); }, {}, 100);
  EXPECT_EQ(taken, kSteps);  // no waiting, whatever max_steps says
  EXPECT_TRUE(o.growth.done);
  EXPECT_EQ(o.growth.paused, 0u);
  // The last check, at the end of the growth: far beyond the limit of the test below
  // (measured: 0.36).
  EXPECT_GT(largest, 0.2);
  for (std::size_t i = 0; i < o.world.particles.size(); ++i)
    EXPECT_EQ(o.world.particles.radius[i], o.growth.final_radius[o.world.particles.id[i]]);
}

TEST(GrainGrowth, WaitingWhileAnOverlapIsAboveTheLimitKeepsTheOverlapsNearIt) {
  Overfilled o = overfilled_box();
  constexpr double kLimit = 0.1;
  double largest = 0.0;
  std::string error;
  try {
    grow_grains(
        o.world, o.growth, kSteps, 100,
        [&](std::uint64_t) { largest = std::max(largest, largest_overlap_fraction(o.world)); },
        growth_pause(o.world, kLimit), 3000);
  } catch (const NumericalError& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("the grains waited more than 3000 steps for the walls to make room"), std::string::npos)
      << error;
  EXPECT_FALSE(o.growth.done);
  EXPECT_GT(o.growth.paused, 3000u);
  EXPECT_LT(o.growth.progress, kSteps);
  // Above the limit by at most what 100 steps of growth add to an overlap: a radius
  // grows by at most 1.8 % of itself in 100 steps here (from 0.737 R to R in 2,000),
  // the overlap of two such grains by twice that — 0.1 + 0.036 (measured: 0.11).
  EXPECT_GT(largest, kLimit);
  EXPECT_LT(largest, kLimit + 0.04);
}
