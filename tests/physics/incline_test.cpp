// A sphere on an incline (gravity tilted by θ, floor y = 0), without damping:
//   θ < μ: it sticks (moves only elastically);
//   θ > μ with rolling resistance: it slides with a = g·(sin θ − tan μ·cos θ);
//   no rolling resistance, small θ: it rolls without slipping with a = 5/7·g·sin θ;
// and on a level floor a rolling sphere is stopped by rolling resistance after the
// distance of a constant resisting moment M = η·(R + 2R)/2·|F_n| (wall k = 2):
//   a = −5·M/(7·m·R), s = v0²/(2|a|).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kRadius = 1e-3;
constexpr double kG = 9.81;

struct Incline {
  World world;
  double mass = sphere_mass(kRadius);

  Incline(double theta_deg, bool rolling, double rolling_limit = 0.4) {
    const double theta = from_degrees(theta_deg);
    world.settings.gravity = {kG * std::sin(theta), -kG * std::cos(theta), 0};
    world.settings.local_damping = 0.0;
    world.settings.threads = 1;
    Material sand = table1(18.0, rolling);
    sand.rolling_limit = rolling_limit;
    world.add_material(sand);
    WallSurface floor;
    floor.friction_angle = from_degrees(18.0);
    floor.rolling = rolling;
    world.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}, floor));
    // Start at the static overlap so that the normal force is steady from the first step.
    const double overlap = mass * kG * std::cos(theta) / wall_stiffness(kRadius);
    world.add_sphere({0, kRadius - overlap, 0}, kRadius);
    world.settings.time_step = 0.05 * std::sqrt(mass / wall_stiffness(kRadius));
    world.prepare();
  }
  double x() const { return world.particles.position[0].x; }
  double vx() const { return world.particles.velocity[0].x; }
};

}  // namespace

TEST(Incline, SticksBelowTheFrictionAngle) {
  // Gravity is switched on suddenly and nothing is damped, so the first elastic
  // overshoot (up to twice the static shear force, 0.54·|F_n| > tan μ·|F_n|) lets the
  // contact slip a little; after that the sphere must stay where it is, oscillating on
  // its shear and rolling springs only.
  Incline inc(15.0, true);
  inc.world.run(20000);
  const double t1 = inc.world.time(), x1 = inc.x();
  inc.world.run(40000);
  const double t2 = inc.world.time(), x2 = inc.x();
  // Elastic amplitudes, doubled for the undamped overshoot: the shear spring F_t/K_s and
  // the rolling spring, which lets the centre roll by R·(F_t·R)/K_r with
  // K_r = β·K_s·R·2R (paper eq. 5, wall radius 2R).
  const double shear = inc.mass * kG * std::sin(from_degrees(15.0));
  const double ks = 0.3 * wall_stiffness(kRadius);
  const double kr = 0.7 * ks * kRadius * 2.0 * kRadius;
  const double elastic = 2.0 * (shear / ks + shear * kRadius * kRadius / kr);
  EXPECT_LT(std::abs(x2 - x1), 2.0 * elastic);
  // A sliding sphere (even at a tenth of the slope's pull) would have gone much further.
  const double sliding = 0.5 * 0.1 * kG * std::sin(from_degrees(15.0)) * (t2 * t2 - t1 * t1);
  EXPECT_LT(std::abs(x2 - x1), 1e-2 * sliding);
}

TEST(Incline, SlidesAboveTheFrictionAngleWithTheCoulombAcceleration) {
  const double theta = from_degrees(25.0);
  Incline inc(25.0, true);
  inc.world.run(20000);
  const double t1 = inc.world.time(), v1 = inc.vx();
  inc.world.run(40000);
  const double t2 = inc.world.time(), v2 = inc.vx();
  const double expected = kG * (std::sin(theta) - std::tan(from_degrees(18.0)) * std::cos(theta));
  // Coulomb friction is saturated throughout, so the net force is constant and the
  // leapfrog velocity exact up to round-off (measured: 4e-12 relative).
  EXPECT_NEAR((v2 - v1) / (t2 - t1), expected, 1e-6 * expected);
}

TEST(Incline, RollsWithoutSlippingWithoutRollingResistance) {
  const double theta = from_degrees(10.0);
  Incline inc(10.0, false);
  inc.world.run(100000);
  const double t = inc.world.time();
  const double expected = 5.0 / 7.0 * kG * std::sin(theta);
  // From rest: x = ½·a·t². The undamped tangential spring vibrates about the rolling
  // solution; its contribution to x is bounded by the elastic deflection, ~1e-5 of
  // the distance rolled (measured 1.0e-5).
  EXPECT_NEAR(2.0 * inc.x() / (t * t), expected, 1e-3 * expected);
  // Rolling, not sliding: v = −ω_z·R.
  EXPECT_NEAR(-inc.world.particles.angular_velocity[0].z * kRadius, inc.vx(), 0.02 * inc.vx());
}

namespace {

// Rolls a sphere on the level floor from v0 (without slip) and reports where it stopped
// translating and when its spin first reached zero.
struct Stop {
  double distance = -1.0;        // m
  double spin_stop_time = -1.0;  // s
  double final_speed = 0.0;      // m/s
};

Stop roll_until_stopped(double rolling_limit, double v0, double duration) {
  Incline level(0.0, true, rolling_limit);
  level.world.particles.velocity[0] = {v0, 0, 0};
  level.world.particles.angular_velocity[0] = {0, 0, -v0 / kRadius};
  Stop s;
  while (level.world.time() < duration) {
    level.world.step();
    if (s.distance < 0.0 && level.vx() <= 0.0) s.distance = level.x();
    if (s.spin_stop_time < 0.0 && level.world.particles.angular_velocity[0].z >= 0.0)
      s.spin_stop_time = level.world.time();
  }
  s.final_speed = std::abs(level.vx());
  return s;
}

}  // namespace

// η = 0.2: friction can hold the no-slip condition (5/7·1.5·η < tan μ), so rolling
// resistance alone decelerates the sphere: a = −5·M/(7·m·R), M = η·1.5R·m·g.
TEST(RollingResistance, StopsARollingSphereAfterTheClosedFormDistance) {
  const double eta = 0.2, v0 = 0.05;
  const double deceleration = 5.0 / 7.0 * eta * 1.5 * kG;
  const double distance = v0 * v0 / (2.0 * deceleration);
  const Stop s = roll_until_stopped(eta, v0, 3.0 * v0 / deceleration);
  ASSERT_GT(s.distance, 0.0) << "the sphere never stopped";
  // The moment needs a rotation of M/K_r to build up and the sphere then rocks on the
  // rolling spring; both are ~1e-5 of the stopping distance (measured 1.1e-5).
  EXPECT_NEAR(s.distance, distance, 1e-3 * distance);
  EXPECT_LT(s.final_speed, 0.01 * v0);  // and it stays stopped
}

// Table 1, η = 0.4: the moment needed to stop the spin exceeds what friction can
// balance without slip, so the spin is stopped first — I·dω/dt = −(1.5η − tan μ)·m·g·R —
// and the sphere then slides to rest under Coulomb friction: s = v0²/(2·tan μ·g).
TEST(RollingResistance, TableOneSphereStopsSpinningThenSlidesToRest) {
  const double eta = 0.4, v0 = 0.05, mu = std::tan(from_degrees(18.0));
  const double spin_deceleration = (1.5 * eta - mu) * kG / 0.4;  // of ω·R, I = 0.4·m·R²
  const double spin_stop = v0 / spin_deceleration;
  const double distance = v0 * v0 / (2.0 * mu * kG);
  const Stop s = roll_until_stopped(eta, v0, 3.0 * v0 / (mu * kG));
  ASSERT_GT(s.distance, 0.0);
  // The spring build-up of the rolling moment and the slip transient shift both by a
  // few 1e-4 (measured 7e-4 and 5e-4).
  EXPECT_NEAR(s.spin_stop_time, spin_stop, 5e-3 * spin_stop);
  EXPECT_NEAR(s.distance, distance, 5e-3 * distance);
  EXPECT_LT(s.final_speed, 0.01 * v0);
}
