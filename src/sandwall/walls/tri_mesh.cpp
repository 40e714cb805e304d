#include "sandwall/walls/tri_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "sandwall/core/error.hpp"

namespace sandwall {
namespace {

// Compressed rows from (key, value) lists, values kept in insertion order.
void build_rows(std::size_t keys, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& items,
                std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& values) {
  start.assign(keys + 1, 0);
  for (const auto& [k, v] : items) ++start[k + 1];
  for (std::size_t k = 0; k < keys; ++k) start[k + 1] += start[k];
  values.resize(items.size());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const auto& [k, v] : items) values[fill[k]++] = v;
}

}  // namespace

TriMesh TriMesh::from_triangles(const std::vector<std::array<Vec3, 3>>& corners, const std::string& source,
                                double weld_tolerance) {
  TriMesh mesh;
  if (corners.empty()) throw InputError(source + ": the mesh has no triangles");
  Vec3 lo = corners[0][0], hi = corners[0][0];
  for (const auto& tri : corners)
    for (const Vec3& p : tri)
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
  const double tol = weld_tolerance > 0.0 ? weld_tolerance : 1e-9 * std::max(norm(hi - lo), 1e-300);

  // Weld: snap each corner to a lattice of spacing tol and look it (and the 26
  // neighbouring lattice points) up, so that corners a hair apart across a lattice
  // boundary still merge.
  std::map<std::tuple<long long, long long, long long>, std::uint32_t> lattice;
  auto vertex_of = [&](const Vec3& p) -> std::uint32_t {
    const long long ix = std::llround((p.x - lo.x) / tol), iy = std::llround((p.y - lo.y) / tol),
                    iz = std::llround((p.z - lo.z) / tol);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = lattice.find({ix + dx, iy + dy, iz + dz});
          if (it != lattice.end() && norm(mesh.vertices[it->second] - p) <= tol) return it->second;
        }
    const auto id = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back(p);
    lattice[{ix, iy, iz}] = id;
    return id;
  };

  for (std::size_t t = 0; t < corners.size(); ++t) {
    const auto& c = corners[t];
    const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
    const double area2 = norm(n);
    const double scale = std::max({norm2(c[1] - c[0]), norm2(c[2] - c[0]), norm2(c[2] - c[1])});
    if (!(area2 > 1e-12 * scale) || !is_finite(n))
      throw InputError(source + ": triangle " + std::to_string(t + 1) + " is degenerate (zero area or not finite)");
    std::array<std::uint32_t, 3> ids{vertex_of(c[0]), vertex_of(c[1]), vertex_of(c[2])};
    if (ids[0] == ids[1] || ids[1] == ids[2] || ids[0] == ids[2])
      throw InputError(source + ": triangle " + std::to_string(t + 1) + " has two corners welded together");
    mesh.triangles.push_back(ids);
    mesh.face_normals.push_back((1.0 / area2) * n);
  }

  // Edges: unique vertex pairs, numbered in order of first appearance.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edge_ids;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_tri, vertex_tri, vertex_edge;
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<std::uint32_t, 3> te{};
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto [it, inserted] = edge_ids.try_emplace({a, b}, static_cast<std::uint32_t>(mesh.edges.size()));
      if (inserted) {
        mesh.edges.push_back({a, b});
        vertex_edge.emplace_back(a, it->second);
        vertex_edge.emplace_back(b, it->second);
      }
      te[k] = it->second;
      edge_tri.emplace_back(it->second, t);
      vertex_tri.emplace_back(mesh.triangles[t][k], t);
    }
    mesh.triangle_edges.push_back(te);
  }
  build_rows(mesh.edges.size(), edge_tri, mesh.edge_triangle_start, mesh.edge_triangles);
  build_rows(mesh.vertices.size(), vertex_tri, mesh.vertex_triangle_start, mesh.vertex_triangles);
  build_rows(mesh.vertices.size(), vertex_edge, mesh.vertex_edge_start, mesh.vertex_edges);
  return mesh;
}

}  // namespace sandwall
