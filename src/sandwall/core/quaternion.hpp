// Unit quaternion for the orientation of a sphere. Spheres need no orientation for
// their mechanics; it is carried for output (ParaView glyphs, rotation pictures).
// Generic over the number type like the contact law (core/lanes.hpp): the integrator
// advances kLanes spheres at once with the same arithmetic.
#pragma once

#include <cmath>

#include "sandwall/core/lane_inline.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

template <class R, class V>
struct BasicQuaternion {
  R w = 1.0;
  V v{};  // vector part
};
using Quaternion = BasicQuaternion<double, Vec3>;

template <class R, class V>
SANDWALL_LANE_INLINE BasicQuaternion<R, V> operator*(const BasicQuaternion<R, V>& a, const BasicQuaternion<R, V>& b) {
  return {a.w * b.w - dot(a.v, b.v), a.w * b.v + b.w * a.v + cross(a.v, b.v)};
}

// Orientation after a rotation by the vector `rotation` (axis·angle, rad) applied in
// the fixed frame. Uses the half-angle Cayley form: no trigonometric call, exactly unit
// length after renormalisation, second-order accurate in the angle, which is all the
// per-step increments ω·dt (≪ 1 rad) need.
template <class R, class V>
SANDWALL_LANE_INLINE BasicQuaternion<R, V> rotated(const BasicQuaternion<R, V>& q, const V& rotation) {
  using std::sqrt;
  const BasicQuaternion<R, V> dq{1.0, R(0.5) * rotation};
  BasicQuaternion<R, V> r = dq * q;
  const R inv = 1.0 / sqrt(r.w * r.w + norm2(r.v));
  r.w *= inv;
  r.v *= inv;
  return r;
}

}  // namespace sandwall
