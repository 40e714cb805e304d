#include "sandwall/walls/wall.hpp"

namespace sandwall {

Wall make_plane_wall(std::string name, const Vec3& point, const Vec3& normal, WallSurface surface) {
  Wall w;
  w.name = std::move(name);
  PlaneShape plane;
  plane.point = point;
  plane.normal = normalized(normal);
  w.shape = plane;
  w.surface = surface;
  w.moment_reference = point;
  return w;
}

Wall make_mesh_wall(std::string name, TriMesh mesh, WallSurface surface) {
  Wall w;
  w.name = std::move(name);
  w.moment_reference = mesh.vertices.empty() ? Vec3{} : mesh.vertices[0];
  w.shape = MeshShape{std::move(mesh), {}};
  w.surface = surface;
  return w;
}

}  // namespace sandwall
