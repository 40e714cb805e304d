// Wall: a rigid, kinematic boundary of infinite mass (docs/physics.md "Sphere–wall
// contact"). Its shape is fixed in its own frame; the wall moves by a translation
// whose rate is prescribed (`velocity`) or set each step by a controller. After every
// step the wall holds the resultant force and moment the spheres exert on it.
#pragma once

#include <cstdint>
#include <string>
#include <variant>

#include "sandwall/contact/material.hpp"
#include "sandwall/walls/mesh_grid.hpp"
#include "sandwall/walls/tri_mesh.hpp"

namespace sandwall {

// An infinite plane through `point` whose `normal` points towards the spheres;
// optionally bounded to the rectangle |u| ≤ half_u, |v| ≤ half_v around `point`
// (a sphere is in reach while its centre projects inside the rectangle).
struct PlaneShape {
  Vec3 point;   // m
  Vec3 normal;  // unit
  bool bounded = false;
  Vec3 axis_u, axis_v;                // unit, in the plane, for a bounded plane
  double half_u = 0.0, half_v = 0.0;  // m
};

struct MeshShape {
  TriMesh mesh;
  MeshGrid grid;  // built by the World once the sphere sizes are known
};

struct Wall {
  std::string name;
  std::variant<PlaneShape, MeshShape> shape;
  WallSurface surface;
  Vec3 translation;       // m, from the shape's own frame to its current place
  Vec3 velocity;          // m/s, prescribed or controller-set
  Vec3 moment_reference;  // m, point (own frame) about which `moment` is taken

  // Resultants of the last step.
  Vec3 force;              // N, total force of the spheres on the wall
  Vec3 moment;             // N·m, about moment_reference + translation
  double stiffness = 0.0;  // N/m, Σ K_n of its contacts (servo control)
  std::uint32_t contact_count = 0;

  bool is_plane() const { return std::holds_alternative<PlaneShape>(shape); }
};

Wall make_plane_wall(std::string name, const Vec3& point, const Vec3& normal, WallSurface surface = {});
Wall make_mesh_wall(std::string name, TriMesh mesh, WallSurface surface = {});

}  // namespace sandwall
