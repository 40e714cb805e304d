// Plane motion (WorldSettings::planar, the 2D mode): the spheres move in the x–y
// plane and turn about z only. What would take them out of it is taken up, and what
// stays in the plane is untouched:
//   a sphere rolling down an incline whose gravity also pulls along z rolls exactly
//   (bit for bit) as under the in-plane gravity alone, at a = 5/7·g·sin θ;
//   two spheres whose centres are offset along z collide, and neither leaves its
//   plane nor turns about x or y, while in 3D the same collision does both.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kRadius = 1e-3;
constexpr double kG = 9.81;

World incline(double theta_deg, double g_z, bool planar) {
  World w;
  const double theta = from_degrees(theta_deg);
  w.settings.gravity = {kG * std::sin(theta), -kG * std::cos(theta), g_z};
  w.settings.local_damping = 0.0;
  w.settings.threads = 1;
  w.settings.planar = planar;
  w.add_material(table1(18.0, false));
  WallSurface floor;
  floor.friction_angle = from_degrees(18.0);
  floor.rolling = false;
  w.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}, floor));
  const double mass = sphere_mass(kRadius);
  const double overlap = mass * kG * std::cos(theta) / wall_stiffness(kRadius);
  w.add_sphere({0, kRadius - overlap, 0}, kRadius);
  w.settings.time_step = 0.05 * std::sqrt(mass / wall_stiffness(kRadius));
  w.prepare();
  return w;
}

}  // namespace

TEST(PlaneMotion, GravityAlongZIsTakenUpAndTheSphereRollsInItsPlane) {
  const double theta = from_degrees(10.0);
  World in_plane = incline(10.0, 0.0, true);
  World pulled = incline(10.0, 0.5 * kG, true);
  World free = incline(10.0, 0.5 * kG, false);
  for (World* w : {&in_plane, &pulled, &free}) w->run(100000);
  const ParticleStore& a = in_plane.particles;
  const ParticleStore& b = pulled.particles;
  // The floor's contact has no z velocity to resist, so the pull along z changes no
  // force in the plane: the same bits as without it.
  EXPECT_EQ(b.position[0].x, a.position[0].x);
  EXPECT_EQ(b.position[0].y, a.position[0].y);
  EXPECT_EQ(b.velocity[0].x, a.velocity[0].x);
  EXPECT_EQ(b.angular_velocity[0].z, a.angular_velocity[0].z);
  EXPECT_EQ(b.position[0].z, 0.0);
  EXPECT_EQ(b.velocity[0].z, 0.0);
  EXPECT_EQ(b.angular_velocity[0].x, 0.0);
  EXPECT_EQ(b.angular_velocity[0].y, 0.0);
  // Rolling without slip from rest, x = ½·a·t² with a = 5/7·g·sin θ (the tolerance of
  // Incline.RollsWithoutSlippingWithoutRollingResistance, the same motion).
  const double t = pulled.time();
  const double expected = 5.0 / 7.0 * kG * std::sin(theta);
  EXPECT_NEAR(2.0 * b.position[0].x / (t * t), expected, 1e-3 * expected);
  // Without the constraint the sphere goes off along z (it slides down the tilt
  // of the combined gravity): the test can tell the two apart.
  EXPECT_GT(std::abs(free.particles.position[0].z), 1e3 * kRadius * 1e-6);
  EXPECT_NE(free.particles.angular_velocity[0].x, 0.0);
}

TEST(PlaneMotion, AnObliqueCollisionLeavesBothSpheresInTheirPlanes) {
  const auto collide = [](bool planar, bool lanes) {
    World w;
    w.settings.local_damping = 0.0;
    w.settings.threads = 1;
    w.settings.planar = planar;
    w.settings.simd_lanes = lanes;
    w.add_material(table1(18.0, true));
    // Centres offset by 0.6 R along z: the contact normal leans out of the plane.
    // Apart by 0.1 R at first: they meet after ~1,600 steps and part ~100 later.
    w.add_sphere({0, 0, 0}, kRadius);
    w.add_sphere({2.0 * kRadius, 0.2 * kRadius, 0.6 * kRadius}, kRadius);
    w.particles.velocity[1] = {-0.5, 0, 0};
    w.particles.angular_velocity[1] = {0, 0, 30.0};
    w.settings.time_step = 0.02 * std::sqrt(sphere_mass(kRadius) / pair_stiffness(kRadius, kRadius));
    w.prepare();
    w.run(4000);
    return w;
  };
  const World planar = collide(true, true);
  const ParticleStore& p = planar.particles;
  // They met and parted: the struck sphere moves off along −x.
  ASSERT_LT(p.velocity[0].x, -0.1) << "no collision";
  EXPECT_EQ(planar.pairs.touching_count(), 0u);
  EXPECT_EQ(p.position[0].z, 0.0);
  EXPECT_EQ(p.position[1].z, 0.6 * kRadius);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(p.velocity[s].z, 0.0);
    EXPECT_EQ(p.angular_velocity[s].x, 0.0);
    EXPECT_EQ(p.angular_velocity[s].y, 0.0);
  }
  // The contact force did lean out of the plane: in 3D the spheres move apart along z.
  const World spatial = collide(false, true);
  EXPECT_GT(spatial.particles.position[1].z - spatial.particles.position[0].z, 0.6 * kRadius + 1e-9);
  // Lanes and one by one: the same bits in plane motion too.
  const World one_by_one = collide(true, false);
  for (int s = 0; s < 2; ++s) {
    EXPECT_EQ(one_by_one.particles.position[s].x, p.position[s].x);
    EXPECT_EQ(one_by_one.particles.angular_velocity[s].z, p.angular_velocity[s].z);
  }
}
