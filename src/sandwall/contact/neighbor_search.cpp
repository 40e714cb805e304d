#include "sandwall/contact/neighbor_search.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/core/parallel.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sandwall {
namespace {

struct Grid {
  std::array<int, 3> cells{1, 1, 1};
  Vec3 origin;
  Vec3 cell_size;
  Vec3 period;  // box length along periodic axes (0 elsewhere)
  std::array<bool, 3> periodic{};

  // Clamped before the conversion: a place far outside the grid, or not a number (a
  // corrupt state's), must not overflow the int.
  int cell_coordinate(const Vec3& p, int k) const {
    const double c = std::floor((p[k] - origin[k]) / cell_size[k]);
    if (!(c >= 0.0)) return 0;  // below the grid, or not a number
    return static_cast<int>(std::min(c, static_cast<double>(cells[k] - 1)));
  }
  std::size_t index(int cx, int cy, int cz) const {
    return (static_cast<std::size_t>(cz) * cells[1] + cy) * cells[0] + cx;
  }
};

const char* axis_name(int k) { return k == 0 ? "x" : (k == 1 ? "y" : "z"); }

Grid make_grid(const std::vector<Vec3>& position, const std::vector<double>& radius, double skin,
               const Domain& domain) {
  const double r_max = radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
  const double min_cell = std::max(2.0 * r_max + skin, 1e-300);
  Grid g;
  g.periodic = domain.periodic;
  Vec3 lo = domain.lower;
  Vec3 hi = domain.upper;
  for (int k = 0; k < 3; ++k) {
    if (domain.periodic[k]) continue;
    // A non-periodic axis spans the spheres themselves.
    lo[k] = hi[k] = position.empty() ? 0.0 : position[0][k];
    for (const Vec3& p : position) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(hi[k] - lo[k]))
      throw InputError(
          fmt::format("the spheres (or the periodic box) span an extent along {} that is not finite", axis_name(k)));
  // Keep the number of cells proportional to the number of spheres, whatever the extent.
  const double max_cells = 8.0 * static_cast<double>(position.size()) + 27.0;
  double cell = min_cell;
  for (;;) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k) total *= std::max(1.0, std::floor((hi[k] - lo[k]) / cell));
    if (total <= max_cells) break;
    cell *= 1.25;
  }
  for (int k = 0; k < 3; ++k) {
    const double extent = hi[k] - lo[k];
    g.origin[k] = lo[k];
    if (domain.periodic[k]) {
      if (extent / min_cell < 3.0)
        throw InputError(
            fmt::format("periodic length along {} ({:.4g} m) must be at least 3 × (2·R_max + skin) = "
                        "{:.4g} m",
                        axis_name(k), extent, 3.0 * min_cell));
      g.cells[k] = std::max(3, static_cast<int>(std::floor(extent / cell)));
      g.cell_size[k] = extent / g.cells[k];
      g.period[k] = extent;
    } else {
      g.cells[k] = std::max(1, static_cast<int>(std::floor(extent / cell)));
      g.cell_size[k] = std::max(extent / g.cells[k], cell);
    }
  }
  return g;
}

}  // namespace

std::vector<NeighborPair> find_neighbors_grid(const std::vector<Vec3>& position, const std::vector<double>& radius,
                                              double skin, const Domain& domain) {
  const std::size_t n = position.size();
  const Grid g = make_grid(position, radius, skin, domain);
  const std::size_t cell_count = static_cast<std::size_t>(g.cells[0]) * g.cells[1] * g.cells[2];

  // Counting sort of the spheres into cells; within a cell, spheres stay in index order.
  std::vector<std::array<int, 3>> cell_of(n);
  std::vector<std::uint32_t> cell_start(cell_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = {g.cell_coordinate(position[i], 0), g.cell_coordinate(position[i], 1),
                  g.cell_coordinate(position[i], 2)};
    ++cell_start[g.index(cell_of[i][0], cell_of[i][1], cell_of[i][2]) + 1];
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start[c + 1] += cell_start[c];
  std::vector<std::uint32_t> cell_items(n);
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      cell_items[fill[g.index(cell_of[i][0], cell_of[i][1], cell_of[i][2])]++] = static_cast<std::uint32_t>(i);
  }

  int threads = 1;
#ifdef _OPENMP
  if (n >= kParallelMinItems) threads = omp_get_max_threads();
#endif
  std::vector<std::vector<NeighborPair>> per_thread(threads);
  const double skin_ = skin;

#pragma omp parallel num_threads(threads)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    std::vector<NeighborPair>& out = per_thread[t];
    std::vector<NeighborPair> row;
    // Contiguous blocks of spheres per thread: concatenating the blocks in thread order
    // gives the list sorted by the first index, whatever the thread count.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      row.clear();
      const Vec3 xi = position[i];
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            std::array<int, 3> c{cell_of[i][0] + dx, cell_of[i][1] + dy, cell_of[i][2] + dz};
            Vec3 shift;
            std::array<int, 3> periods{};
            bool outside = false;
            for (int k = 0; k < 3; ++k) {
              if (c[k] >= 0 && c[k] < g.cells[k]) continue;
              if (!g.periodic[k] || g.cells[k] == 1) {
                outside = true;
                break;
              }
              // Wrapping past the upper edge sees the image of the lower cells, shifted up.
              if (c[k] < 0) {
                c[k] += g.cells[k];
                shift[k] = -g.period[k];
                periods[k] = -1;
              } else {
                c[k] -= g.cells[k];
                shift[k] = g.period[k];
                periods[k] = 1;
              }
            }
            if (outside) continue;
            const std::size_t cell = g.index(c[0], c[1], c[2]);
            const std::uint8_t image = image_code(periods);
            for (std::uint32_t s = cell_start[cell]; s < cell_start[cell + 1]; ++s) {
              const std::uint32_t j = cell_items[s];
              if (j <= i) continue;
              const Vec3 d = position[j] + shift - xi;
              const double reach = radius[i] + radius[j] + skin_;
              if (norm2(d) < reach * reach) row.push_back({static_cast<std::uint32_t>(i), j, image});
            }
          }
      std::sort(row.begin(), row.end(),
                [](const NeighborPair& a, const NeighborPair& b) { return a.second < b.second; });
      out.insert(out.end(), row.begin(), row.end());
    }
  }
  if (threads == 1) return std::move(per_thread[0]);
  std::vector<NeighborPair> pairs;
  std::size_t total = 0;
  for (const auto& v : per_thread) total += v.size();
  pairs.reserve(total);
  for (const auto& v : per_thread) pairs.insert(pairs.end(), v.begin(), v.end());
  return pairs;
}

std::vector<NeighborPair> find_neighbors_brute_force(const std::vector<Vec3>& position,
                                                     const std::vector<double>& radius, double skin,
                                                     const Domain& domain) {
  std::vector<NeighborPair> pairs;
  const Vec3 len = domain.length();
  for (std::size_t i = 0; i < position.size(); ++i)
    for (std::size_t j = i + 1; j < position.size(); ++j)
      for (int ix = -1; ix <= 1; ++ix)
        for (int iy = -1; iy <= 1; ++iy)
          for (int iz = -1; iz <= 1; ++iz) {
            const std::array<int, 3> image{ix, iy, iz};
            Vec3 shift;
            bool allowed = true;
            for (int k = 0; k < 3; ++k) {
              if (image[k] != 0 && !domain.periodic[k]) allowed = false;
              shift[k] = image[k] * len[k];
            }
            if (!allowed) continue;
            const Vec3 d = position[j] + shift - position[i];
            const double reach = radius[i] + radius[j] + skin;
            if (norm2(d) < reach * reach)
              pairs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), image_code(image)});
          }
  return pairs;
}

}  // namespace sandwall
