#include "sandwall/distributed/slab_decomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "sandwall/core/error.hpp"
#include "sandwall/core/random.hpp"

namespace sandwall {
namespace {

std::vector<Vec3> random_centres(std::size_t n) {
  Random random(3);
  std::vector<Vec3> c(n);
  for (Vec3& x : c) x = {random.uniform(0.0, 0.1), random.uniform(0.0, 0.02), random.uniform(0.0, 0.005)};
  return c;
}

TEST(SlabDecomposition, SlabsHoldEqualCountsAndEveryPositionHasOneOwner) {
  const std::vector<Vec3> centres = random_centres(1001);
  for (int parts : {1, 2, 3, 4, 7}) {
    const SlabDecomposition slabs = SlabDecomposition::balanced(centres, parts);
    ASSERT_EQ(slabs.parts(), parts);
    std::vector<int> count(parts, 0);
    for (const Vec3& c : centres) ++count[slabs.owner(c.x)];
    // 1001 centres: ⌊1001·r/R⌋ below the r-th cut, so the counts differ by one at most.
    EXPECT_LE(*std::max_element(count.begin(), count.end()) - *std::min_element(count.begin(), count.end()), 1);
    // Far outside the specimen a sphere still has an owner: the outer slabs are open.
    EXPECT_EQ(slabs.owner(-1.0), 0);
    EXPECT_EQ(slabs.owner(1.0), parts - 1);
    // A cut belongs to the slab above it.
    for (int r = 1; r < parts; ++r) EXPECT_EQ(slabs.owner(slabs.cuts()[r]), r);
  }
}

TEST(SlabDecomposition, HoldersAreTheOwnerAndTheSlabsWithinTheHalo) {
  const SlabDecomposition slabs = SlabDecomposition::balanced(random_centres(400), 4);
  const std::vector<double>& cut = slabs.cuts();
  std::vector<int> holders;
  const double halo = 1e-3;
  // Just inside slab 1 at its lower cut: slab 0 holds it as a ghost.
  slabs.holders(cut[1] + 0.5 * halo, halo, holders);
  EXPECT_EQ(holders, (std::vector<int>{0, 1}));
  // In the middle of slab 1 (slabs are ~25 mm wide): only its owner.
  slabs.holders(0.5 * (cut[1] + cut[2]), halo, holders);
  EXPECT_EQ(holders, (std::vector<int>{1}));
  // A halo wider than a slab reaches the slabs beyond the neighbours.
  slabs.holders(0.5 * (cut[1] + cut[2]), 0.04, holders);
  EXPECT_EQ(holders, (std::vector<int>{0, 1, 2, 3}));
}

TEST(SlabDecomposition, MoreRanksThanSpheresIsRefused) {
  EXPECT_THROW(SlabDecomposition::balanced(random_centres(3), 4), InputError);
  EXPECT_THROW(SlabDecomposition::balanced(random_centres(3), 0), InputError);
  EXPECT_THROW(SlabDecomposition::weighted(random_centres(3), {1.0, 1.0, 1.0}, 4), InputError);
}

// The work of every slab over its centres' weights.
std::vector<double> slab_weights(const SlabDecomposition& slabs, const std::vector<Vec3>& centres,
                                 const std::vector<double>& weight) {
  std::vector<double> sum(slabs.parts(), 0.0);
  for (std::size_t i = 0; i < centres.size(); ++i) sum[slabs.owner(centres[i].x)] += weight[i];
  return sum;
}

TEST(SlabDecomposition, WeightedCutsGiveEverySlabTheSameWork) {
  const std::vector<Vec3> centres = random_centres(2000);
  // Spheres in the first fifth of the box (x < 20 mm, the passive wedge at a left
  // wall, say) cost four times the others.
  std::vector<double> weight(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) weight[i] = centres[i].x < 0.02 ? 4.0 : 1.0;
  for (int parts : {2, 3, 5}) {
    const SlabDecomposition slabs = SlabDecomposition::weighted(centres, weight, parts);
    const std::vector<double> work = slab_weights(slabs, centres, weight);
    const double total = std::accumulate(work.begin(), work.end(), 0.0);
    // Equal within one sphere's weight (4) of the total's share.
    for (double w : work) EXPECT_NEAR(w, total / parts, 4.0) << parts << " slabs";
    // The costly slab is narrower: the first cut lies left of the equal-count one.
    EXPECT_LT(slabs.cuts()[1], SlabDecomposition::balanced(centres, parts).cuts()[1]);
  }
  // Equal weights: equal counts, as balanced() cuts them (±1).
  const SlabDecomposition even = SlabDecomposition::weighted(centres, std::vector<double>(centres.size(), 1.0), 4);
  const std::vector<double> counts = slab_weights(even, centres, std::vector<double>(centres.size(), 1.0));
  EXPECT_LE(*std::max_element(counts.begin(), counts.end()) - *std::min_element(counts.begin(), counts.end()), 1.0);
}

}  // namespace
}  // namespace sandwall
