// The engine-made benchmark packings (`sandwall bench --generate N`): exactly N
// spheres inside the box, no overlap beyond what 100 kPa makes, and mechanically
// stable — the tiled packing keeps its contacts under the benchmark's own stepping
// (shifted tiles did not: their joints gave way and 95 % of the contacts were gone
// within 2000 steps).
#include "sandwall/scenarios/bench_packing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "sandwall/scenarios/throughput_bench.hpp"
#include "test_support.hpp"

using namespace sandwall;

TEST(BenchPacking, TiledPackingIsDenseAndStable) {
  // Just over one tile's worth: 2 × 2 × 2 tiles of 501 grains, minus the surplus.
  const std::size_t n = kTileSpheres + 1;
  const std::string dir = sandwall::testing::temp_path("bench_packings");
  std::filesystem::remove_all(dir);
  const std::string path = cached_bench_packing(dir, n, 7, [](const std::string&, const std::string&) {});
  const Packing p = read_packing(path);
  ASSERT_EQ(p.centres.size(), n);
  double solid = 0.0, worst_overlap = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      // Inside the box up to the wall overlap of 100 kPa (≪ 1 % of a radius).
      EXPECT_GT(p.centres[i][a], 0.99 * p.radii[i]);
      EXPECT_LT(p.centres[i][a], p.box[a] - 0.99 * p.radii[i]);
    }
    solid += 4.0 / 3.0 * M_PI * p.radii[i] * p.radii[i] * p.radii[i];
    for (std::size_t j = i + 1; j < n; ++j) {
      const double overlap = p.radii[i] + p.radii[j] - norm(p.centres[j] - p.centres[i]);
      worst_overlap = std::max(worst_overlap, overlap / std::min(p.radii[i], p.radii[j]));
    }
  }
  // Dense: μ = 0 compaction of this size distribution gives a solid fraction ≈ 0.6.
  EXPECT_GT(solid / (p.box.x * p.box.y * p.box.z), 0.55);
  // Mirror joints make head-on pairs whose overlap is twice the wall overlap: a few
  // per mille of a radius at 100 kPa; 5 % would mean a bad joint.
  EXPECT_LT(worst_overlap, 0.05);

  // The same file again comes from the cache, unchanged.
  EXPECT_EQ(cached_bench_packing(dir, n, 7, [](const std::string&, const std::string&) {}), path);

  BenchOptions start{path, 1, 0, 1};
  BenchOptions later{path, 2000, 0, 1};
  const BenchResult a = run_throughput_bench(start), b = run_throughput_bench(later);
  EXPECT_GT(static_cast<double>(a.contacts), 2.0 * static_cast<double>(n)) << "coordination above 4";
  EXPECT_GT(static_cast<double>(b.contacts), 0.95 * static_cast<double>(a.contacts)) << "the packing holds together";
  // The reference packing (bench/packing_5000.txt) rebuilds its neighbour list twice
  // in these 2000 steps; a loosening packing rebuilds every few dozen.
  EXPECT_LE(b.rebuilds, 2u) << "no more motion than in the reference packing";
}

// The tiles divide N where they can, so that no grain is dropped from under the top
// wall (a dropped hole left a rattler in the 10⁶ packing of version 2): 10³ … 10⁶ tile
// exactly; a prime N falls back to the least tiling and drops its surplus.
TEST(BenchPacking, TilesDivideTheSphereCountWhereTheyCan) {
  EXPECT_EQ(bench_tiles_per_axis(1'000), 1u);
  EXPECT_EQ(bench_tiles_per_axis(10'000), 2u);            // 8 tiles of 1,250
  EXPECT_EQ(bench_tiles_per_axis(100'000), 5u);           // 125 of 800
  EXPECT_EQ(bench_tiles_per_axis(1'000'000), 10u);        // 1,000 of 1,000 (7 would drop 188)
  EXPECT_EQ(bench_tiles_per_axis(kTileSpheres + 1), 2u);  // prime: 8 tiles, 7 dropped
  for (std::size_t n : {1'000u, 10'000u, 100'000u, 1'000'000u, 74'000u}) {
    const std::size_t k = bench_tiles_per_axis(n);
    EXPECT_EQ(n % (k * k * k), 0u) << n;
    EXPECT_LE(n / (k * k * k), kTileSpheres) << n;
  }
}
