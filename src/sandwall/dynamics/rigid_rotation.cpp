#include "sandwall/dynamics/rigid_rotation.hpp"

#include <cmath>

namespace sandwall {
namespace {

double& component(Vec3& v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }

// sin x and cos x, |x| ≤ 1/64 by their Taylor polynomials, beyond by the library: a
// grain's turn in one step is a small angle (ω·dt ~ 1e-5), and the polynomials' next
// terms, x⁹/9! and x⁸/8!, are below 1e-19 of the value there — within rounding —
// without the library's two calls (with the change of frame below, the clump step
// 1.14 × faster, docs/performance.md "Clumps").
struct SinCos {
  double sin, cos;
};
SinCos sin_cos(double x) {
  if (std::abs(x) > 1.0 / 64.0) return {std::sin(x), std::cos(x)};
  const double x2 = x * x;
  return {x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0))),
          1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0))};
}

// The exact flow of H_k = L_k²/(2 I_k) for `h`: the body turns about its axis k by
// θ = (L_k/I_k)·h. L is fixed in space, so in the body its components turn by −θ about
// axis k: `l_body`, L's body components, turns with the body (L_k unchanged).
void turn_about_body_axis(Quaternion& q, Vec3& l_body, const std::array<double, 3>& inertia, int k, double h) {
  const double theta = component(l_body, k) / inertia[static_cast<std::size_t>(k)] * h;
  const SinCos half = sin_cos(0.5 * theta);
  Vec3 axis{};
  component(axis, k) = half.sin;
  q = q * Quaternion{half.cos, axis};  // a turn about a body axis composes on the right
  const double c = 1.0 - 2.0 * half.sin * half.sin, s = 2.0 * half.sin * half.cos;  // cos θ, sin θ
  double& a = component(l_body, (k + 1) % 3);
  double& b = component(l_body, (k + 2) % 3);
  const double a0 = a;
  a = c * a0 + s * b;
  b = c * b - s * a0;
}

}  // namespace

Vec3 angular_velocity(const Quaternion& q, const Vec3& l, const std::array<double, 3>& inertia) {
  const Vec3 lb = to_body(q, l);
  return to_fixed(q, {lb.x / inertia[0], lb.y / inertia[1], lb.z / inertia[2]});
}

double rotational_energy(const Quaternion& q, const Vec3& l, const std::array<double, 3>& inertia) {
  const Vec3 lb = to_body(q, l);
  return 0.5 * (lb.x * lb.x / inertia[0] + lb.y * lb.y / inertia[1] + lb.z * lb.z / inertia[2]);
}

Quaternion rotate_freely(const Quaternion& q0, const Vec3& l, const std::array<double, 3>& inertia, double dt) {
  Quaternion q = q0;
  Vec3 lb = to_body(q0, l);
  turn_about_body_axis(q, lb, inertia, 0, 0.5 * dt);
  turn_about_body_axis(q, lb, inertia, 1, 0.5 * dt);
  turn_about_body_axis(q, lb, inertia, 2, dt);
  turn_about_body_axis(q, lb, inertia, 1, 0.5 * dt);
  turn_about_body_axis(q, lb, inertia, 0, 0.5 * dt);
  // Each turn is a unit quaternion: the product drifts from unit length only by round-off.
  const double n = std::sqrt(q.w * q.w + norm2(q.v));
  return {q.w / n, (1.0 / n) * q.v};
}

}  // namespace sandwall
