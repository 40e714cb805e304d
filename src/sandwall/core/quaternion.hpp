// Unit quaternion for the orientation of a sphere. Spheres need no orientation for
// their mechanics; it is carried for output (ParaView glyphs, rotation pictures).
#pragma once

#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct Quaternion {
  double w = 1.0;
  Vec3 v{};  // vector part
};

constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - dot(a.v, b.v), a.w * b.v + b.w * a.v + cross(a.v, b.v)};
}

// Orientation after a rotation by the vector `rotation` (axis·angle, rad) applied in
// the fixed frame. Uses the half-angle Cayley form: no trigonometric call, exactly unit
// length after renormalisation, second-order accurate in the angle, which is all the
// per-step increments ω·dt (≪ 1 rad) need.
inline Quaternion rotated(const Quaternion& q, const Vec3& rotation) {
  const Quaternion dq{1.0, 0.5 * rotation};
  Quaternion r = dq * q;
  const double inv = 1.0 / std::sqrt(r.w * r.w + norm2(r.v));
  r.w *= inv;
  r.v *= inv;
  return r;
}

}  // namespace sandwall
