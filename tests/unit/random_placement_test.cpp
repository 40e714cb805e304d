// Random placement: no two spheres overlap (across periodic faces too), every sphere
// lies inside the box and clear of the obstacle, a flat box gives one layer, the same
// seed gives the same places, and a box too small for the spheres is an input error,
// not a hang.
#include "sandwall/particles/random_placement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sandwall/core/error.hpp"

using namespace sandwall;

namespace {

std::vector<double> radii(std::size_t n, std::uint64_t seed) {
  Random random(seed);
  std::vector<double> r(n);
  for (double& x : r) x = random.uniform(0.5, 1.5);
  return r;
}

}  // namespace

TEST(RandomPlacement, NoOverlapInsideTheBoxAndClearOfTheObstacle) {
  const std::vector<double> r = radii(2000, 1);
  const double side = 30.0;
  PlacementBox box{{0, 0, 0}, {side, side, side}, {false, false, true}, {}};
  // An obstacle: the half space y < 0.3·x/side·side (a ramp on the floor).
  box.clearance = [](const Vec3& x) { return (x.y - 0.3 * x.x) / std::sqrt(1.0 + 0.09); };
  Random random(7);
  const std::vector<Vec3> c = place_randomly(r, box, random, "test");
  double solid = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    solid += 4.0 / 3.0 * std::numbers::pi * r[i] * r[i] * r[i];
    EXPECT_GE(c[i].x, r[i]);
    EXPECT_LE(c[i].x, side - r[i]);
    EXPECT_GE(c[i].y, r[i]);
    EXPECT_LE(c[i].y, side - r[i]);
    EXPECT_GE(c[i].z, 0.0);
    EXPECT_LT(c[i].z, side);
    EXPECT_GE(box.clearance(c[i]), r[i] - 1e-12);
    for (std::size_t j = 0; j < i; ++j) {
      Vec3 d = c[j] - c[i];
      d.z -= side * std::round(d.z / side);  // the periodic image
      ASSERT_GE(norm(d), r[i] + r[j]) << i << " overlaps " << j;
    }
  }
  EXPECT_GT(solid / (side * side * side), 0.25) << "a dense enough start for the test to mean something";
}

TEST(RandomPlacement, AFlatAxisGivesOneLayerWithoutOverlap) {
  // The 2D mode's layer: centres on z = 0.5, discs that do not overlap in the plane,
  // at an area fraction random sequential addition reaches easily (jamming ≈ 0.55).
  const std::vector<double> r = radii(1500, 5);
  const double side = 110.0;  // area fraction 0.42
  const PlacementBox box{{0, 0, 0.5}, {side, side, 0.5}, {false, false, false}, {}};
  Random random(11);
  const std::vector<Vec3> c = place_randomly(r, box, random, "test");
  double area = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    area += std::numbers::pi * r[i] * r[i];
    ASSERT_EQ(c[i].z, 0.5);
    EXPECT_GE(c[i].x, r[i]);
    EXPECT_LE(c[i].x, side - r[i]);
    EXPECT_GE(c[i].y, r[i]);
    EXPECT_LE(c[i].y, side - r[i]);
    for (std::size_t j = 0; j < i; ++j) ASSERT_GE(norm(c[j] - c[i]), r[i] + r[j]) << i << " overlaps " << j;
  }
  EXPECT_GT(area / (side * side), 0.35) << "a dense enough layer for the test to mean something";
}

TEST(RandomPlacement, SameSeedSamePlaces) {
  const std::vector<double> r = radii(80, 2);
  const PlacementBox box{{0, 0, 0}, {12, 12, 12}, {true, false, false}, {}};
  Random a(3), b(3), c(4);
  const auto pa = place_randomly(r, box, a, "test"), pb = place_randomly(r, box, b, "test"),
             pc = place_randomly(r, box, c, "test");
  EXPECT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i], pb[i]);
  EXPECT_NE(pa[0], pc[0]);
}

TEST(RandomPlacement, TooManySpheresIsAnInputError) {
  // 1000 unit spheres in a 10³ box would be a solid fraction of 4.2.
  const std::vector<double> r(1000, 1.0);
  Random random(1);
  try {
    place_randomly(r, {{0, 0, 0}, {10, 10, 10}, {false, false, false}, {}}, random, "box.height_d50", 200);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box.height_d50"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no room"), std::string::npos) << e.what();
  }
}
