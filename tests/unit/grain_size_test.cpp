#include <gtest/gtest.h>

#include "sandwall/particles/grain_size_distribution.hpp"

using namespace sandwall;

TEST(GrainSize, LinearIsUniformByNumberAndSeeded) {
  const auto g = GrainSizeDistribution::linear(0.25e-3, 0.75e-3);
  Random a(7), b(7);
  std::vector<double> d;
  for (int i = 0; i < 20000; ++i) {
    d.push_back(g.sample_diameter(a));
    ASSERT_EQ(d.back(), g.sample_diameter(b));  // same seed, same bits
  }
  const GrainSizeSummary s = summarize(d);
  // Number median of U(0.25, 0.75) mm is 0.5 mm; 20 000 samples: σ ≈ 0.5 mm/√(12·20000)·… ≪ 5 µm.
  EXPECT_NEAR(s.d50_number, 0.5e-3, 5e-6);
  EXPECT_DOUBLE_EQ(g.nominal_d50(), 0.5e-3);
  EXPECT_GE(s.d_min, 0.25e-3);
  EXPECT_LE(s.d_max, 0.75e-3);
  EXPECT_GT(s.d50, s.d50_number);  // by mass the large grains weigh more
}

TEST(GrainSize, TableSamplingReproducesTheMassFractions) {
  // 30 % of the mass below 1 mm, all below 2 mm.
  const auto g = GrainSizeDistribution::table({0.5e-3, 1e-3, 2e-3}, {0.0, 0.3, 1.0});
  Random r(3);
  double below = 0.0, total = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double d = g.sample_diameter(r);
    ASSERT_GE(d, 0.5e-3);
    ASSERT_LE(d, 2e-3);
    const double m = d * d * d;
    total += m;
    if (d < 1e-3) below += m;
  }
  // Sampling noise of the mass fraction with 2e5 grains is ~0.2 %.
  EXPECT_NEAR(below / total, 0.3, 0.01);
  EXPECT_NEAR(g.nominal_d50(), 1e-3 + (0.5 - 0.3) / 0.7 * 1e-3, 1e-12);
}

TEST(GrainSize, BadTablesAreRejected) {
  EXPECT_THROW(GrainSizeDistribution::table({1e-3, 0.5e-3}, {0.0, 1.0}), std::exception);
  EXPECT_THROW(GrainSizeDistribution::table({0.5e-3, 1e-3}, {0.0, 0.9}), std::exception);
  EXPECT_THROW(GrainSizeDistribution::linear(1e-3, 0.5e-3), std::exception);
}
