// The Morton order's cells (particles/spatial_order.hpp): near cubes in an elongated
// box, the order of the box's proportions in a box near a cube.
#include "sandwall/particles/spatial_order.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace sandwall;

namespace {

// Points drawn uniformly in [0, size] (a fixed seed).
std::vector<Vec3> points_in(const Vec3& size, std::size_t n) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> p(n);
  for (Vec3& x : p) x = {u(random) * size.x, u(random) * size.y, u(random) * size.z};
  return p;
}

// Whether the points below `middle` along axis k come first in the order, all of them:
// the curve's first halving is across that axis.
bool halved_first_across(const std::vector<Vec3>& p, const std::vector<std::uint32_t>& order, int k, double middle) {
  const auto below = [&](std::uint32_t i) { return p[i][k] < middle; };
  return std::is_partitioned(order.begin(), order.end(), below);
}

}  // namespace

// The wall shear box's proportions (200 × 40 × 5 d50): in the cells of the box's
// proportions the curve halves the box first along z — the order's first half is the
// lower half of the width —, in near-cube cells across x, the longest axis.
TEST(SpatialOrder, NearCubeCellsHalveAnElongatedBoxAlongItsLength) {
  const Vec3 size{0.1, 0.02, 0.0025};
  const std::vector<Vec3> p = points_in(size, 4000);
  const auto box = morton_order(p, {0, 0, 0}, size, MortonCells::box_proportions);
  const auto cubes = morton_order(p, {0, 0, 0}, size, MortonCells::near_cubes);
  EXPECT_TRUE(halved_first_across(p, box, 2, 0.5 * size.z));
  EXPECT_FALSE(halved_first_across(p, box, 0, 0.5 * size.x));
  EXPECT_TRUE(halved_first_across(p, cubes, 0, 0.5 * size.x));
  // Neighbours in space are near in the order: the mean index distance of each point
  // and its nearest neighbour, over the point count, is several times smaller.
  const auto index_distance = [&](const std::vector<std::uint32_t>& order) {
    std::vector<std::uint32_t> at(p.size());
    for (std::uint32_t k = 0; k < order.size(); ++k) at[order[k]] = k;
    std::vector<std::uint32_t> first, second;
    for (std::uint32_t i = 0; i < p.size(); ++i) {
      std::uint32_t nearest = i == 0 ? 1 : 0;
      for (std::uint32_t j = 0; j < p.size(); ++j)
        if (j != i && norm2(p[j] - p[i]) < norm2(p[nearest] - p[i])) nearest = j;
      first.push_back(at[i]);
      second.push_back(at[nearest]);
    }
    return mean_index_distance(first, second, p.size());
  };
  EXPECT_LT(index_distance(cubes), 0.25 * index_distance(box));
}

// A box whose edges are all within √2 of the longest has the same cells either way,
// and so the same order: a cube's runs keep their bits.
TEST(SpatialOrder, NearCubeCellsOfABoxNearACubeAreItsProportions) {
  for (const Vec3 size : {Vec3{1.0, 1.0, 1.0}, Vec3{1.0, 0.75, 1.05}, Vec3{0.72, 1.0, 1.0}}) {
    const std::vector<Vec3> p = points_in(size, 3000);
    EXPECT_EQ(morton_order(p, {0, 0, 0}, size, MortonCells::box_proportions),
              morton_order(p, {0, 0, 0}, size, MortonCells::near_cubes));
  }
  // Just beyond √2 the shorter axis has a bit less, and the order changes.
  const Vec3 size{1.0, 1.0, 0.7};
  const std::vector<Vec3> p = points_in(size, 3000);
  EXPECT_NE(morton_order(p, {0, 0, 0}, size, MortonCells::box_proportions),
            morton_order(p, {0, 0, 0}, size, MortonCells::near_cubes));
}

// A flat box (one extent zero, a 2D run's plane) and a single point order without
// dividing by zero.
TEST(SpatialOrder, AFlatBoxOrdersInItsPlane) {
  std::vector<Vec3> p = points_in({1.0, 0.5, 0.0}, 500);
  const auto order = morton_order(p, {0, 0, 0}, {1.0, 0.5, 0.0}, MortonCells::near_cubes);
  EXPECT_TRUE(halved_first_across(p, order, 0, 0.5));
  EXPECT_EQ(morton_order({Vec3{0.3, 0.3, 0.3}}, {0.3, 0.3, 0.3}, {0.3, 0.3, 0.3}, MortonCells::near_cubes),
            std::vector<std::uint32_t>{0});
}
