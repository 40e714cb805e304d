#include "sandwall/walls/mesh_contact.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sandwall {

// Real-Time Collision Detection (Ericson, 2005) §5.1.5, by Voronoi regions.
TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, TriangleRegion::vertex0};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, TriangleRegion::vertex1};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return {a + (d1 / (d1 - d3)) * ab, TriangleRegion::edge0};
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, TriangleRegion::vertex2};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return {a + (d2 / (d2 - d6)) * ac, TriangleRegion::edge2};
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
    return {b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b), TriangleRegion::edge1};
  const double denom = 1.0 / (va + vb + vc);
  return {a + (vb * denom) * ab + (vc * denom) * ac, TriangleRegion::face};
}

namespace {

enum class Kind : std::uint8_t { face, edge, vertex };

struct Proposal {
  Kind kind;
  std::uint32_t triangle;  // the triangle that proposed it
  std::uint32_t index;     // triangle, edge or vertex index
  std::uint32_t feature;
  Vec3 point;
  double distance;
  bool stands = false;
};

}  // namespace

int find_mesh_contacts(const TriMesh& mesh, const std::uint32_t* candidates, std::size_t candidate_count,
                       const Vec3& centre, double radius, MeshContactPoint* out, int capacity) {
  // Small and short-lived: a sphere rarely has more than a handful of triangles in reach.
  thread_local std::vector<Proposal> proposals;
  proposals.clear();
  for (std::size_t c = 0; c < candidate_count; ++c) {
    const std::uint32_t t = candidates[c];
    const auto& tri = mesh.triangles[t];
    const TrianglePoint q =
        closest_point_on_triangle(centre, mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]);
    const double distance = norm(q.point - centre);
    if (!(distance < radius)) continue;
    Proposal pr{};
    pr.triangle = t;
    pr.point = q.point;
    pr.distance = distance;
    const int r = static_cast<int>(q.region);
    if (q.region == TriangleRegion::face) {
      pr.kind = Kind::face;
      pr.index = t;
      pr.feature = mesh.face_feature(t);
    } else if (r <= static_cast<int>(TriangleRegion::edge2)) {
      pr.kind = Kind::edge;
      pr.index = mesh.triangle_edges[t][r - 1];
      pr.feature = mesh.edge_feature(pr.index);
    } else {
      pr.kind = Kind::vertex;
      pr.index = tri[r - 4];
      pr.feature = mesh.vertex_feature(pr.index);
    }
    proposals.push_back(pr);
  }
  // Faces, then edges, then vertices; within a kind by feature (deterministic).
  std::sort(proposals.begin(), proposals.end(), [](const Proposal& a, const Proposal& b) {
    return a.kind != b.kind ? a.kind < b.kind : a.feature < b.feature;
  });

  auto face_proposed = [&](std::uint32_t t) {
    for (const Proposal& p : proposals)
      if (p.kind == Kind::face && p.index == t) return true;
    return false;
  };
  auto edge_stands = [&](std::uint32_t e) {
    for (const Proposal& p : proposals)
      if (p.kind == Kind::edge && p.index == e && p.stands) return true;
    return false;
  };
  const double same_point2 = (1e-6 * radius) * (1e-6 * radius);
  auto coincides_with_standing = [&](const Vec3& point) {
    for (const Proposal& p : proposals)
      if (p.stands && norm2(p.point - point) < same_point2) return true;
    return false;
  };
  // Triangle t's own closest point lies elsewhere than `point`: then `point` is no local
  // minimum of the distance over the mesh (a coplanar neighbour's edge under a sphere
  // that lies over a third triangle, as on a floor of narrow strips).
  auto proposes_elsewhere = [&](std::uint32_t t, const Vec3& point) {
    for (const Proposal& p : proposals)
      if (p.triangle == t) return norm2(p.point - point) >= same_point2;
    return false;
  };

  for (std::size_t i = 0; i < proposals.size(); ++i) {
    Proposal& p = proposals[i];
    if (i > 0 && proposals[i - 1].feature == p.feature) continue;  // the same feature from another triangle
    bool stands = true;
    if (p.kind == Kind::edge) {
      for (std::uint32_t k = mesh.edge_triangle_start[p.index]; k < mesh.edge_triangle_start[p.index + 1]; ++k)
        if (face_proposed(mesh.edge_triangles[k]) || proposes_elsewhere(mesh.edge_triangles[k], p.point))
          stands = false;
    } else if (p.kind == Kind::vertex) {
      for (std::uint32_t k = mesh.vertex_triangle_start[p.index]; k < mesh.vertex_triangle_start[p.index + 1]; ++k)
        if (face_proposed(mesh.vertex_triangles[k]) || proposes_elsewhere(mesh.vertex_triangles[k], p.point))
          stands = false;
      for (std::uint32_t k = mesh.vertex_edge_start[p.index]; k < mesh.vertex_edge_start[p.index + 1]; ++k)
        if (edge_stands(mesh.vertex_edges[k])) stands = false;
    }
    if (stands && p.kind != Kind::face && coincides_with_standing(p.point)) stands = false;
    p.stands = stands;
  }

  int count = 0;
  for (const Proposal& p : proposals) {
    if (!p.stands) continue;
    if (count < capacity) out[count] = {p.feature, p.point, p.distance};
    ++count;
  }
  // Report in feature order whatever the kind, so that slots match between steps.
  std::sort(out, out + std::min(count, capacity),
            [](const MeshContactPoint& a, const MeshContactPoint& b) { return a.feature < b.feature; });
  return count;
}

}  // namespace sandwall
