// Objectivity of the incremental history (docs/physics.md): a touching pair carried
// through a rigid rotation keeps |F_s| and |M_r|, both stay tangent to the contact,
// and they turn with the pair.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

// Rodrigues rotation of v by angle |w| about w/|w|.
Vec3 rotate(const Vec3& v, const Vec3& w) {
  const double angle = norm(w);
  if (angle == 0.0) return v;
  const Vec3 k = (1.0 / angle) * w;
  return std::cos(angle) * v + std::sin(angle) * cross(k, v) + (1.0 - std::cos(angle)) * dot(k, v) * k;
}

}  // namespace

TEST(Objectivity, RigidRotationKeepsShearForceAndRollingMoment) {
  const double r = 1e-3;
  World world;
  world.settings.local_damping = 0.0;
  world.settings.threads = 1;
  world.add_material(table1(30.0, true));
  const Vec3 centre{0, 0, 0};
  const Vec3 half{r - 1e-6, 0, 0};  // overlap 2 µm
  world.add_sphere(centre - half, r);
  world.add_sphere(centre + half, r);
  world.settings.time_step = 1e-7;
  world.prepare();

  // Load the contact: slide sphere 1 along y and roll it about z for a few steps.
  const Vec3 x0 = centre - half, x1 = centre + half;
  for (int k = 0; k < 20; ++k) {
    world.particles.position[0] = x0;
    world.particles.position[1] = x1;
    world.particles.velocity[0] = {};
    world.particles.velocity[1] = {0, 0.01, 0.004};
    world.particles.angular_velocity[0] = {};
    world.particles.angular_velocity[1] = {0, 0.5, 2.0};
    world.step();
  }
  const ContactHistory loaded = world.pairs.history.get(0);
  const double fs0 = norm(loaded.shear_force), mr0 = norm(loaded.rolling_moment);
  ASSERT_GT(fs0, 0.0);
  ASSERT_GT(mr0, 0.0);

  // Now rotate the pair rigidly about an oblique axis (with a spin component along the
  // contact normal) by about one radian in 2000 steps, prescribing the motion exactly.
  const Vec3 omega = 1.0 / (2000 * 1e-7) * normalized({0.3, 0.5, 0.8});  // rad/s
  double worst_length = 0.0, worst_tangency = 0.0, worst_direction = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    const Vec3 turn = (k * 1e-7) * omega;
    const Vec3 p0 = rotate(x0 - centre, turn), p1 = rotate(x1 - centre, turn);
    world.particles.position[0] = centre + p0;
    world.particles.position[1] = centre + p1;
    world.particles.velocity[0] = cross(omega, p0);
    world.particles.velocity[1] = cross(omega, p1);
    world.particles.angular_velocity[0] = omega;
    world.particles.angular_velocity[1] = omega;
    world.step();
    const ContactHistory h = world.pairs.history.get(0);
    const Vec3 n = normalized(p1 - p0);
    worst_length = std::max(
        {worst_length, std::abs(norm(h.shear_force) / fs0 - 1.0), std::abs(norm(h.rolling_moment) / mr0 - 1.0)});
    worst_tangency =
        std::max({worst_tangency, std::abs(dot(h.shear_force, n)) / fs0, std::abs(dot(h.rolling_moment, n)) / mr0});
    worst_direction = std::max(worst_direction, norm(h.shear_force - rotate(loaded.shear_force, turn)) / fs0);
  }
  // Exact rotations: only round-off, growing with the number of steps (measured 9e-13).
  EXPECT_LT(worst_length, 1e-10);
  EXPECT_LT(worst_tangency, 1e-12);
  // Splitting the step's rotation into "normal change, then spin about n" is not the
  // rigid rotation itself; the difference is of second order per step (5e-4 rad), so
  // after a radian it stays ~1e-8 (measured 6e-9).
  EXPECT_LT(worst_direction, 1e-6);
}
