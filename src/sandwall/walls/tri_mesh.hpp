// TriMesh: a rigid surface of triangles with its connectivity.
// Vertices are welded on construction (coincident corners of separately stored
// triangles, as in STL, become one vertex), then edges are built, so that every
// contact feature — a face, an edge, a vertex — has one global identity. The
// sphere–mesh contact rule (mesh_contact.hpp) needs that identity to give a sphere
// resting on many coplanar triangles exactly one contact.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct TriMesh {
  std::vector<Vec3> vertices;                                // m
  std::vector<std::array<std::uint32_t, 3>> triangles;       // vertex indices, counter-clockwise
  std::vector<Vec3> face_normals;                            // unit, right-hand rule of the vertex order
  std::vector<std::array<std::uint32_t, 2>> edges;           // vertex indices, smaller first
  std::vector<std::array<std::uint32_t, 3>> triangle_edges;  // edge k joins corners k and k+1

  // Adjacency in compressed rows: the triangles of edge e are
  // edge_triangles[edge_triangle_start[e] .. edge_triangle_start[e+1]).
  std::vector<std::uint32_t> edge_triangle_start, edge_triangles;
  std::vector<std::uint32_t> vertex_triangle_start, vertex_triangles;
  std::vector<std::uint32_t> vertex_edge_start, vertex_edges;

  std::size_t face_count() const { return triangles.size(); }

  // Global feature identities: faces first, then edges, then vertices.
  std::uint32_t face_feature(std::uint32_t t) const { return t; }
  std::uint32_t edge_feature(std::uint32_t e) const { return static_cast<std::uint32_t>(triangles.size()) + e; }
  std::uint32_t vertex_feature(std::uint32_t v) const {
    return static_cast<std::uint32_t>(triangles.size() + edges.size()) + v;
  }

  // Builds a mesh from triangle corner coordinates, welding corners closer than
  // weld_tolerance (default: 1e-9 of the bounding-box diagonal). Degenerate
  // triangles (zero area) are an InputError naming `source` and the triangle.
  static TriMesh from_triangles(const std::vector<std::array<Vec3, 3>>& corners, const std::string& source,
                                double weld_tolerance = -1.0);
};

}  // namespace sandwall
