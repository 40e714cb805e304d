#include "sandwall/scenarios/bench_packing.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

#include "sandwall/core/error.hpp"
#include "sandwall/scenarios/cube_specimen.hpp"

namespace sandwall {

namespace {

// One compacted tile of m grains: centres relative to the tile's lower corner.
Packing compact_tile(std::size_t m, std::uint64_t seed, const ProgressReport& progress) {
  GrainSettings grains;
  grains.distribution = GrainSizeDistribution::linear(0.29e-3, 0.87e-3);
  grains.count = m;
  Material material;  // Table 1
  material.friction_angle = 0.0;
  WorldSettings settings;
  // The grid route: the benchmark packings (and their cached files) stay as they were.
  PlacementSettings grid;
  grid.method = PlacementMethod::grid;
  CubeSpecimen tile = CubeSpecimen::place(grains, material, settings, grid, 0.55, seed);
  CompactionParams p;
  p.stress = 100e3;
  p.wall_max_speed = 1.0;
  tile.compact(p, 0.0, progress);

  const World& w = tile.world;
  const Vec3 lower{
      std::get<PlaneShape>(w.walls[CubeWall::x_minus].shape).point.x + w.walls[CubeWall::x_minus].translation.x,
      std::get<PlaneShape>(w.walls[CubeWall::y_minus].shape).point.y + w.walls[CubeWall::y_minus].translation.y,
      std::get<PlaneShape>(w.walls[CubeWall::z_minus].shape).point.z + w.walls[CubeWall::z_minus].translation.z};
  Packing packing;
  packing.box = tile.size();
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    packing.centres.push_back(w.particles.position[i] - lower);
    packing.radii.push_back(w.particles.radius[i]);
  }
  return packing;
}

}  // namespace

std::size_t bench_tiles_per_axis(std::size_t n) {
  const auto least = static_cast<std::size_t>(std::ceil(std::cbrt(static_cast<double>(n) / kTileSpheres) - 1e-9));
  for (std::size_t k = least; k <= 2 * least; ++k)
    if (n % (k * k * k) == 0) return k;
  return least;
}

Packing generate_bench_packing(std::size_t n, std::uint64_t seed, const ProgressReport& progress) {
  if (n < 100) throw InputError("bench --generate: at least 100 spheres, got " + std::to_string(n));
  if (n > 100'000'000) throw InputError("bench --generate: at most 1e8 spheres, got " + std::to_string(n));
  // k tiles along each axis, each of m grains; a surplus of k³·m over n is taken
  // from the top of the last tile.
  const std::size_t k = bench_tiles_per_axis(n);
  const std::size_t tiles = k * k * k;
  const std::size_t m = (n + tiles - 1) / tiles;
  const Packing tile = compact_tile(m, seed, progress);

  Packing packing;
  packing.box = static_cast<double>(k) * tile.box;
  for (std::size_t t = 0; t < tiles; ++t) {
    const std::size_t index[3] = {t % k, (t / k) % k, t / (k * k)};
    for (std::size_t i = 0; i < tile.centres.size(); ++i) {
      Vec3 x;
      for (int a = 0; a < 3; ++a) {
        // Every other tile mirrored: the grains that lay on a wall face their own
        // mirror images across the joint, head on, so each keeps a partner carrying
        // its wall load. Shifted copies meet at random offsets instead; the joints
        // then give way and the whole packing loosens within a few hundred steps.
        const double local = index[a] % 2 == 0 ? tile.centres[i][a] : tile.box[a] - tile.centres[i][a];
        x[a] = static_cast<double>(index[a]) * tile.box[a] + local;
      }
      packing.centres.push_back(x);
      packing.radii.push_back(tile.radii[i]);
    }
  }
  // Drop the surplus: the highest grains (largest z) of the last tile.
  const std::size_t surplus = packing.centres.size() - n;
  if (surplus > 0) {
    const std::size_t last = packing.centres.size() - tile.centres.size();
    std::vector<std::size_t> order(tile.centres.size());
    std::iota(order.begin(), order.end(), last);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return packing.centres[a].z > packing.centres[b].z; });
    std::vector<std::uint8_t> drop(packing.centres.size(), 0);
    for (std::size_t i = 0; i < surplus; ++i) drop[order[i]] = 1;
    Packing kept;
    kept.box = packing.box;
    for (std::size_t i = 0; i < packing.centres.size(); ++i)
      if (!drop[i]) {
        kept.centres.push_back(packing.centres[i]);
        kept.radii.push_back(packing.radii[i]);
      }
    packing = std::move(kept);
  }
  return packing;
}

std::string cached_bench_packing(const std::string& directory, std::size_t n, std::uint64_t seed,
                                 const ProgressReport& progress) {
  const std::filesystem::path path =
      std::filesystem::path(directory) / ("packing_" + std::to_string(n) + "_seed" + std::to_string(seed) + "_v" +
                                          std::to_string(kBenchPackingVersion) + ".txt");
  if (std::filesystem::exists(path)) return path.string();
  std::filesystem::create_directories(directory);
  const Packing packing = generate_bench_packing(n, seed, progress);
  // Written under a temporary name and renamed: an interrupted generation leaves no
  // half file that a later run would take for the cache.
  const std::filesystem::path partial = path.string() + ".partial";
  write_packing(partial.string(), packing);
  std::filesystem::rename(partial, path);
  return path.string();
}

}  // namespace sandwall
