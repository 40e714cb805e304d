// The free rotation of an asymmetric rigid body (rigid_rotation.hpp) against closed
// forms: over 10⁶ steps its energy stays within a bounded O(dt²) error and |L| in the
// body is kept; near its intermediate axis it flips with the period of the Jacobi
// elliptic solution of Euler's equations (Landau & Lifshitz, Mechanics §37); a
// symmetric top's ω precesses about its symmetry axis at Ω = ω₃(I₃ − I₁)/I₁; a turn
// about a principal axis is a rotation at its constant rate.
#include "sandwall/dynamics/rigid_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

using namespace sandwall;

namespace {

const std::array<double, 3> kInertia{1.0, 2.0, 3.0};  // kg·m², principal

Vec3 times(const std::array<double, 3>& i, const Vec3& w) { return {i[0] * w.x, i[1] * w.y, i[2] * w.z}; }

}  // namespace

TEST(RigidRotation, EnergyStaysBoundedAndTheBodysAngularMomentumKeepsItsLength) {
  const Quaternion q0 = rotated(Quaternion{}, Vec3{0.3, -0.2, 0.9});
  const Vec3 l = to_fixed(q0, times(kInertia, {0.3, 0.5, 0.7}));
  const double e0 = rotational_energy(q0, l, kInertia), dt = 1e-3;
  Quaternion q = q0;
  double worst = 0.0, worst_l = 0.0;
  for (int step = 0; step < 1'000'000; ++step) {
    q = rotate_freely(q, l, kInertia, dt);
    if (step % 100 == 0) {
      worst = std::max(worst, std::abs(rotational_energy(q, l, kInertia) / e0 - 1.0));
      worst_l = std::max(worst_l, std::abs(norm(to_body(q, l)) / norm(l) - 1.0));
    }
  }
  // Measured 1.6e-9 at dt = 1e-3 and 6.4e-9 at 2e-3 (ω ≈ 0.9 rad/s, 143 turns): an O(dt²)
  // error that does not grow with the run's length (a symplectic map).
  EXPECT_LT(worst, 1e-8);
  EXPECT_LT(worst_l, 1e-12);
}

TEST(RigidRotation, NearItsIntermediateAxisTheBodyFlipsWithTheEllipticPeriod) {
  // L² > 2E·I₂: Landau & Lifshitz's case; Ω₂ ∝ sn(τ), τ = λt, period 4K(k)/λ.
  const Vec3 w0{0.01, 1.0, 0.05};
  const Vec3 lb = times(kInertia, w0);
  const double l2 = norm2(lb), e2 = dot(lb, w0);  // L², 2E
  const double i1 = kInertia[0], i2 = kInertia[1], i3 = kInertia[2];
  ASSERT_GT(l2, e2 * i2);
  const double lambda = std::sqrt((i3 - i2) * (l2 - e2 * i1) / (i1 * i2 * i3));
  const double k = std::sqrt((i2 - i1) * (e2 * i3 - l2) / ((i3 - i2) * (l2 - e2 * i1)));
  const double period = 4.0 * std::comp_ellint_1(k) / lambda;  // s, 26.4 s here
  const double dt = 1e-3;
  Quaternion q{};
  const Vec3 l = lb;       // the body frame is the fixed frame at t = 0
  std::vector<double> up;  // times Ω₂ crosses zero upwards
  double before = to_body(q, l).y;
  for (int step = 1; step <= static_cast<int>(10.5 * period / dt); ++step) {
    q = rotate_freely(q, l, kInertia, dt);
    const double now = to_body(q, l).y;
    if (before < 0.0 && now >= 0.0) up.push_back((step - 1 + before / (before - now)) * dt);
    before = now;
  }
  ASSERT_GE(up.size(), 9u);
  const double measured = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  // Measured 3.9e-8 of the period at dt = 1e-3 (26,563 steps a period), 1.6e-7 at 2e-3.
  EXPECT_NEAR(measured / period, 1.0, 2e-7) << "measured " << measured << " s, elliptic " << period << " s";
}

TEST(RigidRotation, ASymmetricTopsSpinPrecessesAtItsClosedFormRate) {
  const std::array<double, 3> top{1.0, 1.0, 2.0};
  const Vec3 w0{0.2, 0.0, 1.5};
  const double omega = 1.5 * (top[2] - top[0]) / top[0];  // Ω = ω₃(I₃ − I₁)/I₁, rad/s
  const Vec3 l = times(top, w0);
  Quaternion q{};
  const double dt = 1e-3;
  const int steps = 20'000;
  for (int s = 0; s < steps; ++s) q = rotate_freely(q, l, top, dt);
  const Vec3 lb = to_body(q, l);
  const double angle = std::atan2(lb.y, lb.x), expected = std::remainder(omega * steps * dt, 2.0 * std::numbers::pi);
  // The phase error of a second-order map: measured 2.24e-5 rad after 30 rad of
  // precession at dt = 1e-3, 8.9e-5 at 2e-3, 5.6e-6 at 5e-4 (dt², a factor of 4 each).
  EXPECT_NEAR(std::remainder(angle - expected, 2.0 * std::numbers::pi), 0.0, 3e-5);
  EXPECT_NEAR(lb.z, top[2] * w0.z, 1e-10);  // L₃ of a symmetric top, to round-off
}

TEST(RigidRotation, ATurnAboutAPrincipalAxisIsARotationAtItsConstantRate) {
  const Vec3 l{0.0, 0.0, kInertia[2] * 0.8};  // ω = 0.8 rad/s about z
  Quaternion q{};
  for (int s = 0; s < 1000; ++s) q = rotate_freely(q, l, kInertia, 1e-3);
  const Vec3 x = to_fixed(q, {1, 0, 0});
  EXPECT_NEAR(std::atan2(x.y, x.x), 0.8, 1e-12);
  EXPECT_NEAR(norm(angular_velocity(q, l, kInertia) - Vec3{0, 0, 0.8}), 0.0, 1e-14);
}

// The same at turns of any size a step: small ones take the sine and cosine from their
// Taylor polynomials, larger than 1/32 rad (half an angle beyond 1/64) from the library
// (rigid_rotation.cpp); on either side of the switch the turn is the exact one.
TEST(RigidRotation, ATurnOfAnySizeAStepIsExact) {
  const double omega = 0.8;  // rad/s about z
  const Vec3 l{0.0, 0.0, kInertia[2] * omega};
  for (const double dt : {1e-3, 0.0390, 0.0391, 0.5}) {
    Quaternion q{};
    const int steps = 100;
    for (int s = 0; s < steps; ++s) q = rotate_freely(q, l, kInertia, dt);
    const Vec3 x = to_fixed(q, {1, 0, 0});
    EXPECT_NEAR(std::remainder(std::atan2(x.y, x.x) - omega * steps * dt, 2.0 * std::numbers::pi), 0.0, 1e-13)
        << "dt " << dt;
    EXPECT_NEAR(std::abs(q.w * q.w + norm2(q.v) - 1.0), 0.0, 1e-15);
  }
}
