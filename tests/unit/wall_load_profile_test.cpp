// The spread of a wall's load along x on hand-placed contact forces: the strip
// stresses, the load's centre and its share next to the pushing wall.
#include "sandwall/analysis/wall_load_profile.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "sandwall/core/error.hpp"

using namespace sandwall;

namespace {

// A wall 0.1 m long and 0.005 m deep from x0 = 0.02 m, strips of 0.01 m, "near" the
// first 0.02 m; the top wall (outward normal +y).
WallStrips top_strips() { return {0.02, 0.1, 0.01, 0.005, {0.0, 1.0, 0.0}, 0.02}; }

}  // namespace

TEST(WallLoadProfile, StripStressesCentreAndShareOfTwoLoads) {
  // 3 N at 0.015 m from the pushing wall, 1 N at 0.055 m, each with a shear part.
  const std::vector<WallForce> forces{{0.035, {0.6, 3.0, 0.1}}, {0.075, {-0.2, 1.0, 0.0}}};
  const WallLoadProfile p = wall_load_profile(forces, top_strips());
  ASSERT_EQ(p.strip_centre.size(), 10u);
  EXPECT_DOUBLE_EQ(p.strip_centre[1], 0.015);
  const double area = 0.01 * 0.005;
  EXPECT_DOUBLE_EQ(p.normal_stress[1], 3.0 / area);
  EXPECT_DOUBLE_EQ(p.shear_stress[1], 0.6 / area);
  EXPECT_DOUBLE_EQ(p.normal_stress[5], 1.0 / area);
  EXPECT_DOUBLE_EQ(p.shear_stress[5], -0.2 / area);
  for (std::size_t k : {0u, 2u, 3u, 4u, 6u, 7u, 8u, 9u}) EXPECT_EQ(p.normal_stress[k], 0.0) << k;
  EXPECT_DOUBLE_EQ(p.normal_force, 4.0);
  // (3·0.015 + 1·0.055) / 4 = 0.025 m; within 0.02 m of the pushing wall: 3 of 4 N.
  EXPECT_NEAR(p.load_centre, 0.025, 1e-15);
  EXPECT_DOUBLE_EQ(p.near_share, 0.75);
}

TEST(WallLoadProfile, AUniformLoadIsCentredAndAContactPastAnEndCountsInTheEndStrip) {
  // 1 N at the middle of every strip: the centre is half the length, a fifth is near.
  std::vector<WallForce> forces;
  for (int k = 0; k < 10; ++k) forces.push_back({0.02 + (k + 0.5) * 0.01, {0.0, 1.0, 0.0}});
  WallStrips strips = top_strips();
  const WallLoadProfile uniform = wall_load_profile(forces, strips);
  EXPECT_NEAR(uniform.load_centre, 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(uniform.near_share, 0.2);
  // Grains under the gaps, before the pushing wall and past the far wall: their load
  // is in the end strips, and the strips still add up to the whole.
  forces.push_back({0.019, {0.0, 2.0, 0.0}});
  forces.push_back({0.125, {0.0, 5.0, 0.0}});
  const WallLoadProfile ends = wall_load_profile(forces, strips);
  const double area = 0.01 * 0.005;
  EXPECT_DOUBLE_EQ(ends.normal_stress.front(), 3.0 / area);
  EXPECT_DOUBLE_EQ(ends.normal_stress.back(), 6.0 / area);
  double sum = 0.0;
  for (double s : ends.normal_stress) sum += s * area;
  EXPECT_NEAR(sum, ends.normal_force, 1e-12);
  EXPECT_DOUBLE_EQ(ends.normal_force, 17.0);
}

TEST(WallLoadProfile, TheBottomWallCountsItsDownwardLoadAndAShortLastStrip) {
  // The bottom wall's outward normal is −y: the sand pushes it down. Strips of 0.03 m
  // over 0.1 m: three whole ones and a last of 0.01 m.
  WallStrips strips{0.0, 0.1, 0.03, 0.005, {0.0, -1.0, 0.0}, 0.02};
  const std::vector<WallForce> forces{{0.095, {0.4, -2.0, 0.0}}};
  const WallLoadProfile p = wall_load_profile(forces, strips);
  ASSERT_EQ(p.strip_centre.size(), 4u);
  EXPECT_DOUBLE_EQ(p.strip_centre[3], 0.095);
  // The last strip's length is 0.1 − 0.09 in floating point: a relative 1e-14 of 0.01.
  EXPECT_NEAR(p.normal_stress[3], 2.0 / (0.01 * 0.005), 1e-12 * 4e4);
  EXPECT_NEAR(p.shear_stress[3], 0.4 / (0.01 * 0.005), 1e-12 * 8e3);
  EXPECT_DOUBLE_EQ(p.normal_force, 2.0);
  EXPECT_EQ(p.near_share, 0.0);
}

TEST(WallLoadProfile, AnUnloadedWallHasNoCentreAndABadStripIsRefused) {
  const WallLoadProfile empty = wall_load_profile({}, top_strips());
  EXPECT_EQ(empty.normal_force, 0.0);
  EXPECT_EQ(empty.load_centre, 0.0);
  EXPECT_EQ(empty.near_share, 0.0);
  WallStrips bad = top_strips();
  bad.strip = 0.0;
  EXPECT_THROW(wall_load_profile({}, bad), InputError);
  bad = top_strips();
  bad.depth = -1.0;
  EXPECT_THROW(wall_load_profile({}, bad), InputError);
}
