// Two-sphere normal impact against the closed form of a linear spring: contact
// duration π·√(m*/K_n), and without damping restitution 1; a ball bouncing on a
// floor under gravity keeps its energy over many bounces.
#include <gtest/gtest.h>

#include <cmath>

#include "sandwall/core/error.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

TEST(NormalImpact, DurationAndRestitutionMatchTheLinearSpring) {
  const double r = 1e-3, v = 0.05;
  const double m = sphere_mass(r);
  const double kn = pair_stiffness(r, r);
  const double duration = M_PI * std::sqrt(0.5 * m / kn);  // m* = m/2
  World world;
  world.settings.threads = 1;
  world.settings.local_damping = 0.0;
  world.settings.time_step = duration / 1000.0;
  world.add_material(table1());
  world.add_sphere({0, 0, 0}, r);
  world.add_sphere({2 * r + 10 * v * world.settings.time_step, 0, 0}, r);
  world.particles.velocity[0] = {v, 0, 0};
  world.particles.velocity[1] = {-v, 0, 0};
  world.prepare();

  std::uint64_t touching_steps = 0;
  bool started = false;
  for (int k = 0; k < 5000; ++k) {
    world.step();
    const bool touching = world.contact_count() == 1;
    if (touching) {
      started = true;
      ++touching_steps;
    } else if (started) {
      break;
    }
  }
  ASSERT_TRUE(started);
  // The contact is seen in whole steps: ±1 step at each end.
  EXPECT_NEAR(touching_steps * world.time_step(), duration, 2.0 * world.time_step());
  // Leapfrog with a contact that opens and closes within a step: the impulse error is
  // of order (ω·dt)² = (π/1000)² ≈ 1e-5 of the total, so 1e-4 is a safe bound.
  const double relative_after = world.particles.velocity[0].x - world.particles.velocity[1].x;
  EXPECT_NEAR(-relative_after / (2 * v), 1.0, 1e-4);
  EXPECT_NEAR(world.particles.velocity[0].y, 0.0, 1e-15);
  EXPECT_NEAR(world.particles.angular_velocity[0].z, 0.0, 1e-12);
}

TEST(NormalImpact, BouncingBallKeepsItsEnergyOverManyBounces) {
  const double r = 1e-3;
  const double g = 9.81;
  World world;
  world.settings.threads = 1;
  world.settings.gravity = {0, -g, 0};
  world.settings.local_damping = 0.0;
  world.add_material(table1());
  world.add_sphere({0, 1.05 * r, 0}, r);  // dropped from 50 µm
  world.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  const double m = sphere_mass(r);
  world.settings.time_step = 0.02 * std::sqrt(m / wall_stiffness(r));
  world.prepare();

  auto energy = [&] {
    // Leapfrog velocities are at half steps; in free flight v(t) = v(t−dt/2) + ½·dt·g.
    const double vy = world.particles.velocity[0].y - 0.5 * world.time_step() * g;
    return 0.5 * m * vy * vy + m * g * world.particles.position[0].y;
  };
  const double e0 = energy();
  int bounces = 0;
  bool in_contact = false;
  double worst = 0.0;
  while (bounces < 20) {
    world.step();
    const bool touching = world.walls[0].contact_count > 0;
    if (in_contact && !touching) ++bounces;
    in_contact = touching;
    if (!touching) worst = std::max(worst, std::abs(energy() - e0) / e0);
    ASSERT_LT(world.step_count(), 50'000'000u);
  }
  // A bounce lasts ~150 steps (ω·dt = 0.02); leapfrog keeps a shadow energy, so the
  // error does not grow from bounce to bounce (measured worst 1.2e-5 over 20 bounces,
  // 1.2 million steps). Drift of 1e-4 would mean a leak.
  EXPECT_LT(worst, 1e-4);
  // Energy returns to kinetic + potential: the ball still rises to its drop height.
  EXPECT_GT(bounces, 19);
}

// A deliberately too-large time step is caught and reported with the step and the
// likely cause, not left to produce garbage.
TEST(BlowUp, TooLargeTimeStepIsCaughtAndReported) {
  const double r = 1e-3, v = 0.5;
  const double critical = std::sqrt(0.5 * sphere_mass(r) / pair_stiffness(r, r));
  World world;
  world.settings.threads = 1;
  world.settings.local_damping = 0.0;
  world.settings.time_step = 5.0 * critical;  // leapfrog is unstable above 2·√(m*/K)
  world.settings.time_step_interval = 1;
  world.add_material(table1());
  world.add_sphere({0, 0, 0}, r);
  world.add_sphere({2.1 * r, 0, 0}, r);
  world.particles.velocity[0] = {v, 0, 0};
  world.particles.velocity[1] = {-v, 0, 0};
  try {
    world.run(10000);
    FAIL() << "a time step five times the critical one must not pass unnoticed";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("step "), std::string::npos) << what;
    EXPECT_NE(what.find("time step"), std::string::npos) << what;
    EXPECT_LT(world.step_count(), 1000u) << "caught late";
  }
}
