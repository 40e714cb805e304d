// The cell grid must find exactly the pairs of the O(N²) reference, with the same
// image shifts, on random polydisperse packings, with and without periodic axes.
#include "sandwall/contact/neighbor_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "sandwall/core/random.hpp"

using namespace sandwall;

namespace {

struct Case {
  std::array<bool, 3> periodic;
  std::uint64_t seed;
};

void expect_same_pairs(const Case& c) {
  Random rng(c.seed);
  Domain domain{{0, 0, 0}, {6e-3, 5e-3, 4e-3}, c.periodic};
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < 600; ++i) {
    r.push_back(rng.uniform(0.1e-3, 0.35e-3));
    Vec3 p{rng.uniform(0, 6e-3), rng.uniform(0, 5e-3), rng.uniform(0, 4e-3)};
    x.push_back(p);
  }
  const double skin = 0.05e-3;
  auto grid = find_neighbors_grid(x, r, skin, domain);
  auto brute = find_neighbors_brute_force(x, r, skin, domain);
  auto key = [](const NeighborPair& p) { return std::make_tuple(p.first, p.second, p.shift.x, p.shift.y, p.shift.z); };
  std::sort(brute.begin(), brute.end(), [&](const auto& a, const auto& b) { return key(a) < key(b); });
  ASSERT_GT(brute.size(), 500u) << "the packing should be dense enough to test something";
  ASSERT_EQ(grid.size(), brute.size());
  for (std::size_t k = 0; k < grid.size(); ++k) EXPECT_EQ(key(grid[k]), key(brute[k])) << "pair " << k;
  // The contract: sorted by (first, second).
  EXPECT_TRUE(std::is_sorted(grid.begin(), grid.end(), [](const auto& a, const auto& b) {
    return std::tie(a.first, a.second) < std::tie(b.first, b.second);
  }));
}

}  // namespace

TEST(NeighborSearch, MatchesBruteForceWithoutPeriodicAxes) { expect_same_pairs({{false, false, false}, 1}); }
TEST(NeighborSearch, MatchesBruteForcePeriodicZ) { expect_same_pairs({{false, false, true}, 2}); }
TEST(NeighborSearch, MatchesBruteForcePeriodicXZ) { expect_same_pairs({{true, false, true}, 3}); }
TEST(NeighborSearch, MatchesBruteForceFullyPeriodic) { expect_same_pairs({{true, true, true}, 4}); }

TEST(NeighborSearch, FindsPairAcrossPeriodicBoundary) {
  Domain domain{{0, 0, 0}, {1.0, 1.0, 1.0}, {true, false, false}};
  const std::vector<Vec3> x{{0.02, 0.5, 0.5}, {0.97, 0.5, 0.5}};
  const std::vector<double> r{0.03, 0.03};
  const auto pairs = find_neighbors_grid(x, r, 0.01, domain);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(pairs[0].shift.x, -1.0);  // the image of sphere 1 sits at −0.03
}

TEST(NeighborSearch, RejectsPeriodicBoxTooSmallForTheGrains) {
  Domain domain{{0, 0, 0}, {1.0, 1.0, 0.1}, {false, false, true}};
  const std::vector<Vec3> x{{0.5, 0.5, 0.05}};
  const std::vector<double> r{0.04};
  try {
    find_neighbors_grid(x, r, 0.0, domain);
    FAIL() << "expected an InputError";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("periodic length along z"), std::string::npos) << e.what();
  }
}
