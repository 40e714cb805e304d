// Benchmark packings of any size, made by the engine itself (`sandwall bench
// --generate N`), so that throughput can be measured from 10³ to 10⁶ spheres without
// a reference code, and written in the packing format the reference codes read
// (bench/peers/run.sh times them on the same file).
// A dense tile of at most kTileSpheres grains is compacted in a box of six
// frictionless walls (μ = 0 during compaction gives the densest packing, as in the
// paper's preparation), and tiled k × k × k times to reach N, every other tile
// mirrored so that the grains of the wall-made faces meet their mirror images. The
// radii follow the reference packing: uniform diameters 0.29–0.87 mm.
#pragma once

#include <cstdint>
#include <string>

#include "sandwall/io/packing_file.hpp"
#include "sandwall/scenarios/compaction_search.hpp"

namespace sandwall {

inline constexpr std::size_t kTileSpheres = 4000;
// Part of the cache file name: a packing made by an older generator is not reused.
// Version 3: the tiles chosen to divide n where they can (bench_tiles_per_axis).
inline constexpr int kBenchPackingVersion = 3;

// k, the tiles along each axis for n spheres: the least k whose tiles hold at most
// kTileSpheres, or a larger one up to twice that whose k³ divides n, so that no grain
// is dropped. A surplus of k³·m over n is taken from the top of the last tile, and
// the grains under that hole are free to move: the 10⁶ packing of version 2 (k = 7,
// 188 grains dropped) had a rattler there that forced a neighbour rebuild every ~43
// steps; with k = 10 (tiles of 1000) nothing is dropped.
std::size_t bench_tiles_per_axis(std::size_t n);

// A dense packing of exactly n spheres (seeded), in a box with its lower corner at
// the origin.
Packing generate_bench_packing(std::size_t n, std::uint64_t seed, const ProgressReport& progress);

// The packing of n spheres cached at `directory`/packing_<n>_seed<seed>_v<version>.txt:
// reused if present, otherwise generated and written there first. Returns its path.
std::string cached_bench_packing(const std::string& directory, std::size_t n, std::uint64_t seed,
                                 const ProgressReport& progress);

}  // namespace sandwall
