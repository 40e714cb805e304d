// ParticleStore: every sphere's state as structure-of-arrays.
// Hot per-step data (position, velocity, angular velocity, force, torque) lives in
// contiguous arrays of Vec3, one array per quantity, so that the contact and
// integration loops stream through memory. Derived constants (mass, inertia and
// their inverses) are computed once when a sphere is added.
#pragma once

#include <cstdint>
#include <vector>

#include "sandwall/core/quaternion.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct ParticleStore {
  // Hot state.
  std::vector<Vec3> position;          // m
  std::vector<Vec3> velocity;          // m/s, at the half step (leapfrog)
  std::vector<Vec3> angular_velocity;  // rad/s, at the half step
  std::vector<Vec3> force;             // N, accumulated during a step
  std::vector<Vec3> torque;            // N·m, accumulated during a step

  // Per-sphere constants.
  std::vector<double> radius;           // m
  std::vector<double> mass;             // kg, m = ρ·4/3·πR³
  std::vector<double> inverse_mass;     // 1/kg
  std::vector<double> inverse_inertia;  // 1/(kg·m²), I = 2/5·m·R²
  std::vector<std::uint16_t> material;  // index into the World's materials
  std::vector<std::uint32_t> id;        // order in which the sphere was added (stable across reordering)

  // Reporting state.
  std::vector<Vec3> rotation;           // rad, accumulated ∫ω dt (docs/physics.md "Particles")
  std::vector<Vec3> displacement;       // m, ∫v dt since the stage started (unwrapped)
  std::vector<Quaternion> orientation;  // output only

  std::size_t size() const { return position.size(); }
  double solid_volume() const;  // m³, Σ 4/3·π·R³

  // Adds a sphere at rest; returns its index.
  std::size_t add(const Vec3& centre, double sphere_radius, double density, std::uint16_t material_index);

  // Changes sphere i's radius, and with it its mass and moment of inertia (a sphere
  // of `density` growing in place: its position, velocity and history stay).
  void set_radius(std::size_t i, double sphere_radius, double density);

  // Reorders every array so that new index k holds the sphere formerly at order[k].
  void permute(const std::vector<std::uint32_t>& order);

  void clear_forces();
  void reset_displacement();
};

}  // namespace sandwall
