// The cell grid must find exactly the pairs of the O(N²) reference, with the same
// image shifts, on random polydisperse packings, with and without periodic axes.
#include "sandwall/contact/neighbor_search.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
  auto key = [](const NeighborPair& p) { return std::make_tuple(p.first, p.second, p.image); };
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
  EXPECT_EQ(pairs[0].image, image_code({-1, 0, 0}));  // the image of sphere 1 sits at −0.03
  const Vec3 shift = domain.image_shift(pairs[0].image);
  EXPECT_EQ(shift.x, -1.0);  // exactly one period
  EXPECT_EQ(shift.y, 0.0);
  EXPECT_EQ(shift.z, 0.0);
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

// The one-byte image code of every shift the grid can find decodes to that shift,
// bit for bit, and the code of a decoded shift is the code again.
TEST(NeighborSearch, ImageCodesDecodeToExactPeriods) {
  const Domain domain{{-0.3e-3, 0.1e-3, 2e-3}, {5.7e-3, 4.1e-3, 3.9e-3}, {true, true, true}};
  const Vec3 length = domain.length();
  for (int ix = -1; ix <= 1; ++ix)
    for (int iy = -1; iy <= 1; ++iy)
      for (int iz = -1; iz <= 1; ++iz) {
        const std::uint8_t code = image_code({ix, iy, iz});
        const Vec3 shift = domain.image_shift(code);
        const int periods[3] = {ix, iy, iz};
        for (int k = 0; k < 3; ++k) {
          const double expected = periods[k] == 0 ? 0.0 : (periods[k] < 0 ? -length[k] : length[k]);
          EXPECT_EQ(shift[k], expected) << "code " << int(code) << " axis " << k;
          EXPECT_FALSE(std::signbit(shift[k]) && periods[k] == 0) << "a zero shift must be +0";
        }
        EXPECT_EQ(image_of_shift(shift), code);
      }
  EXPECT_EQ(image_code({0, 0, 0}), kSameImage);
}
