// The critical time step of the clumps' bodies (docs/engine.md "Time step"): a body
// moves as one, so its members' own estimates (each a free sphere of its mass) do not
// bound it — the union weighs less than its members' sum, and a contact far from the
// centroid turns the whole body about it.
//
// Per body, as for a sphere, translation and rotation apart: √(M/ΣK_n) over its
// members' contacts, and 1/√λ with λ the largest eigenvalue of I^{-1/2}·K_rot·I^{-1/2}
// in the body's principal frame, K_rot the rotational stiffness of its contacts about
// the centroid — for a contact at r from it with normal n, normal stiffness K_n,
// tangential K_t and rolling K_r,
//   K_n·(r × n)(r × n)ᵀ + K_t·(|r|²·1 − r rᵀ − (r × n)(r × n)ᵀ) + K_r·1
// (the springs' torques r × F for a small turn θ: F = −K_n (n·(θ × r)) n − K_t (the
// tangential part of θ × r)). A wall's contact takes K_t = K_n, as a sphere's estimate
// does.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sandwall/core/symmetric_eigen.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

class World;

// The contacts' stiffness on each body of a World, summed contact by contact.
class BodyStiffness {
 public:
  explicit BodyStiffness(const World& world);

  // A contact of member `sphere` at `contact_point` (m) with unit normal `normal`.
  void add(std::uint32_t sphere, const Vec3& contact_point, const Vec3& normal, double normal_stiffness,
           double tangential_stiffness, double rolling_stiffness);
  // s, the smallest critical step of the bodies in contact (∞ where none is).
  double critical_step() const;

 private:
  const World& world_;
  std::vector<double> normal_;     // N/m, Σ K_n a body
  std::vector<Matrix3> rotation_;  // N·m/rad, K_rot a body (fixed frame)
};

}  // namespace sandwall
