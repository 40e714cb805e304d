// MeshGrid: a uniform grid over a mesh's triangles, so that the neighbour rebuild
// finds the triangles near a sphere without testing them all.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sandwall/walls/tri_mesh.hpp"

namespace sandwall {

class MeshGrid {
 public:
  MeshGrid() = default;
  // cell: edge length of the (cubic) cells, m; typically the largest sphere diameter.
  MeshGrid(const TriMesh& mesh, double cell);

  bool empty() const { return cell_start_.empty(); }
  double cell() const { return cell_; }

  // Appends to `out` (sorted, unique) the triangles whose bounding box overlaps the
  // box centre ± reach, in the mesh frame.
  void query(const Vec3& centre, double reach, std::vector<std::uint32_t>& out) const;

 private:
  std::array<int, 3> cells_{0, 0, 0};
  Vec3 origin_;
  double cell_ = 0.0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_triangles_;
  std::vector<std::array<Vec3, 2>> boxes_;  // per triangle: lower, upper corner

  std::array<int, 3> coordinate(const Vec3& p) const;
};

}  // namespace sandwall
