#include "sandwall/walls/mesh_grid.hpp"

#include <algorithm>
#include <cmath>

namespace sandwall {

MeshGrid::MeshGrid(const TriMesh& mesh, double cell) {
  Vec3 lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Vec3& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], v[k]);
      hi[k] = std::max(hi[k], v[k]);
    }
  // Bounded number of cells even for a coarse mesh under tiny spheres.
  cell_ = cell;
  for (;;) {
    double total = 1.0;
    for (int k = 0; k < 3; ++k) total *= std::floor((hi[k] - lo[k]) / cell_) + 1.0;
    if (total <= 4.0 * static_cast<double>(mesh.face_count()) + 64.0) break;
    cell_ *= 1.25;
  }
  origin_ = lo;
  for (int k = 0; k < 3; ++k) cells_[k] = static_cast<int>(std::floor((hi[k] - lo[k]) / cell_)) + 1;

  boxes_.resize(mesh.face_count());
  std::vector<std::pair<std::uint32_t, std::uint32_t>> items;  // (cell, triangle)
  for (std::uint32_t t = 0; t < mesh.face_count(); ++t) {
    Vec3 a = mesh.vertices[mesh.triangles[t][0]], b = a;
    for (int c = 1; c < 3; ++c)
      for (int k = 0; k < 3; ++k) {
        a[k] = std::min(a[k], mesh.vertices[mesh.triangles[t][c]][k]);
        b[k] = std::max(b[k], mesh.vertices[mesh.triangles[t][c]][k]);
      }
    boxes_[t] = {a, b};
    const auto ca = coordinate(a), cb = coordinate(b);
    for (int z = ca[2]; z <= cb[2]; ++z)
      for (int y = ca[1]; y <= cb[1]; ++y)
        for (int x = ca[0]; x <= cb[0]; ++x)
          items.emplace_back(static_cast<std::uint32_t>((z * cells_[1] + y) * cells_[0] + x), t);
  }
  const std::size_t count = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
  cell_start_.assign(count + 1, 0);
  for (const auto& [c, t] : items) ++cell_start_[c + 1];
  for (std::size_t c = 0; c < count; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_triangles_.resize(items.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (const auto& [c, t] : items) cell_triangles_[fill[c]++] = t;
}

std::array<int, 3> MeshGrid::coordinate(const Vec3& p) const {
  std::array<int, 3> c{};
  // Clamped before the conversion: a place far outside, or not a number, must not
  // overflow the int.
  for (int k = 0; k < 3; ++k) {
    const double cell = std::floor((p[k] - origin_[k]) / cell_);
    c[k] = cell >= 0.0 ? static_cast<int>(std::min(cell, static_cast<double>(cells_[k] - 1))) : 0;
  }
  return c;
}

void MeshGrid::query(const Vec3& centre, double reach, std::vector<std::uint32_t>& out) const {
  const std::size_t begin = out.size();
  const Vec3 lo{centre.x - reach, centre.y - reach, centre.z - reach};
  const Vec3 hi{centre.x + reach, centre.y + reach, centre.z + reach};
  for (int k = 0; k < 3; ++k)
    if (hi[k] < origin_[k] || lo[k] > origin_[k] + cells_[k] * cell_) return;
  const auto ca = coordinate(lo), cb = coordinate(hi);
  for (int z = ca[2]; z <= cb[2]; ++z)
    for (int y = ca[1]; y <= cb[1]; ++y)
      for (int x = ca[0]; x <= cb[0]; ++x) {
        const std::size_t c = (static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x;
        for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
          const std::uint32_t t = cell_triangles_[s];
          const auto& box = boxes_[t];
          if (box[1].x < lo.x || box[0].x > hi.x || box[1].y < lo.y || box[0].y > hi.y || box[1].z < lo.z ||
              box[0].z > hi.z)
            continue;
          out.push_back(t);
        }
      }
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end());
  out.erase(std::unique(out.begin() + static_cast<std::ptrdiff_t>(begin), out.end()), out.end());
}

}  // namespace sandwall
