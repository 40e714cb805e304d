// Carrying history vectors from the previous tangent plane into the current one.
// The tangential force and the rolling moment are incremental (paper eqs. 2, 5):
// their stored values were tangent to the contact plane of the previous step. When
// the pair moves rigidly the plane rotates, and the stored vectors must rotate with
// it, or a rigid rotation would create or destroy force (objectivity).
// docs/physics.md: rotate by the change of the normal (axis n_prev × n), then about n by
// the mean spin ½(ω_A + ω_B)·n·dt. Both rotations are exact rotations (lengths are
// kept to round-off) built without trigonometric calls.
#pragma once

#include "sandwall/core/lane_inline.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

// Rotation that takes the unit vector `from` onto the unit vector `to` along the great
// circle, applied to v: Rodrigues' formula with the unnormalised axis k = from × to,
// R·v = c·v + k × v + k·(k·v)/(1 + c), c = from·to. Valid for c > −1 (the normal
// cannot flip within one step).
inline Vec3 rotate_between(const Vec3& v, const Vec3& from, const Vec3& to) {
  const Vec3 k = cross(from, to);
  const double c = dot(from, to);
  return c * v + cross(k, v) + (dot(k, v) / (1.0 + c)) * k;
}

// Rotation of a vector tangent to n about n by `angle` (rad), as the Cayley form of
// the half angle t = angle/2: cos = (1 − t²)/(1 + t²), sin = 2t/(1 + t²). This is an
// exact rotation by 2·atan(angle/2) = angle·(1 − angle²/12 + …), accurate far beyond
// the per-step increments it is used for (|angle| ≲ 1e-4 rad).
inline Vec3 rotate_about_normal(const Vec3& v, const Vec3& n, double angle) {
  const double t = 0.5 * angle;
  const double inv = 1.0 / (1.0 + t * t);
  return ((1.0 - t * t) * inv) * v + (2.0 * t * inv) * cross(n, v);
}

// Both steps together, prepared once per contact and step and applied to every
// history vector of the contact (shear force, rolling moment). The result is
// projected on the current plane to remove the normal component that round-off would
// otherwise accumulate over millions of steps. Generic over the number type like
// the contact law (contact/kinematics.hpp).
template <class R, class V>
class BasicTangentPlaneCarry {
 public:
  SANDWALL_LANE_INLINE BasicTangentPlaneCarry(const V& previous_normal, const V& normal, const R& twist_angle)
      : normal_(normal), axis_(cross(previous_normal, normal)), cosine_(dot(previous_normal, normal)) {
    inverse_one_plus_cosine_ = 1.0 / (1.0 + cosine_);
    const R t = 0.5 * twist_angle;
    const R inv = 1.0 / (1.0 + t * t);
    twist_cos_ = (1.0 - t * t) * inv;
    twist_sin_ = 2.0 * t * inv;
  }
  SANDWALL_LANE_INLINE V operator()(const V& v) const {
    const V turned = cosine_ * v + cross(axis_, v) + (dot(axis_, v) * inverse_one_plus_cosine_) * axis_;
    return tangential_part(twist_cos_ * turned + twist_sin_ * cross(normal_, turned), normal_);
  }

 private:
  V normal_, axis_;
  R cosine_, inverse_one_plus_cosine_, twist_cos_ = 1.0, twist_sin_ = 0.0;
};
using TangentPlaneCarry = BasicTangentPlaneCarry<double, Vec3>;

inline Vec3 carry_to_tangent_plane(const Vec3& v, const Vec3& previous_normal, const Vec3& normal, double twist_angle) {
  return TangentPlaneCarry(previous_normal, normal, twist_angle)(v);
}

}  // namespace sandwall
