// Clumps in a World (clumps.hpp) against closed forms: a clump flying freely turns as
// the free rigid body of rigid_rotation.hpp, keeps its shape and moves at its
// velocity; under gravity it falls with g, its body's weight and not its members'
// sum; on an incline a two-sphere clump lying along the slope sticks, slides with
// a = g·(sin θ − tan μ·cos θ), or tips over its lower member where statics says:
// it tips when its centroid's vertical falls beyond that member's contact,
// tan θ > (d/2)/R; and a state saved mid-run resumes to the same bits.
#include <gtest/gtest.h>

#include <cmath>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/dynamics/rigid_rotation.hpp"
#include "sandwall/world/time_step.hpp"
#include "sandwall/world/world.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kG = 9.81;

ClumpTemplate three_spheres() {
  return ClumpTemplate::from_members(
      {{{0, 0, 0}, 1.0e-3}, {{1.2e-3, 0, 0}, 0.8e-3}, {{0.4e-3, 0.9e-3, 0.3e-3}, 0.6e-3}});
}

double largest_distance_change(const World& w, const std::vector<Vec3>& start) {
  double worst = 0.0;
  const auto& x = w.particles.position;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      worst = std::max(worst, std::abs(norm(x[i] - x[j]) - norm(start[i] - start[j])) / norm(start[i] - start[j]));
  return worst;
}

}  // namespace

TEST(Clump, FlyingFreelyItTurnsAsARigidBodyKeepsItsShapeAndMovesAtItsVelocity) {
  World w;
  w.settings.local_damping = 0.0;
  w.settings.time_step = 1e-6;
  w.settings.threads = 1;
  w.add_material(table1());
  const std::uint32_t shape = w.add_clump_template(three_spheres());
  const Quaternion q0 = rotated(Quaternion{}, Vec3{0.2, 0.4, -0.1});
  w.add_clump(shape, {0.01, 0.02, 0.03}, q0);
  ASSERT_EQ(w.particles.size(), 3u);
  w.prepare();
  const Vec3 v{0.05, -0.02, 0.01}, l{2e-12, -1e-12, 3e-12};  // m/s, N·m·s
  w.clumps.velocity[0] = v;
  w.clumps.angular_momentum[0] = l;
  const std::vector<Vec3> start = w.particles.position;
  const double e0 = w.kinetic_energy();
  const int steps = 20000;
  w.run(steps);
  // The same map as rigid_rotation.hpp's, step by step: the same bits.
  Quaternion q = q0;
  for (int s = 0; s < steps; ++s) q = rotate_freely(q, l, w.clumps.inertia[0], 1e-6);
  EXPECT_EQ(w.clumps.orientation[0].w, q.w);
  EXPECT_EQ(w.clumps.angular_momentum[0].x, l.x);  // no torque: L exactly kept
  // x += dt·v summed 2·10⁴ times at |x| ≈ 0.04 m: round-off of ~10⁻¹³ m.
  EXPECT_NEAR(norm(w.clumps.position[0] - (Vec3{0.01, 0.02, 0.03} + (steps * 1e-6) * v)), 0.0, 2e-13);
  EXPECT_LT(largest_distance_change(w, start), 1e-12);
  // Kinetic energy: translation exact, rotation within the splitting's bounded error.
  EXPECT_NEAR(w.kinetic_energy() / e0, 1.0, 1e-9);
  // A member's velocity is its body's at its place: v + ω × (x − x_c).
  const Vec3 omega = w.clumps.angular_velocity(0);
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 expected = w.clumps.velocity[0] + cross(omega, w.particles.position[i] - w.clumps.position[0]);
    EXPECT_NEAR(norm(w.particles.velocity[i] - expected), 0.0, 1e-15);
  }
}

TEST(Clump, FallsWithGravityItsBodysWeightNotItsMembersSum) {
  World w;
  w.settings.local_damping = 0.0;
  w.settings.time_step = 1e-6;
  w.settings.gravity = {0, -kG, 0};
  w.add_material(table1());
  // Two members overlapping by half: their spheres' masses sum to 1.185 × the body's.
  w.add_clump(w.add_clump_template(ClumpTemplate::from_members({{{0, 0, 0}, 1e-3}, {{1e-3, 0, 0}, 1e-3}})), {0, 0, 0});
  double members = 0.0;
  for (double m : w.particles.mass) members += m;
  ASSERT_GT(members / w.clumps.mass[0], 1.18);
  w.run(1000);
  EXPECT_NEAR(w.clumps.velocity[0].y / (-kG * 1000 * 1e-6), 1.0, 1e-12);
  EXPECT_NEAR(norm(w.clumps.angular_momentum[0]), 0.0, 1e-30);
}

TEST(Clump, GrowsInPlaceAsOneBody) {
  World w;
  w.settings.time_step = 1e-6;
  w.add_material(table1());
  const std::uint32_t shape = w.add_clump_template(three_spheres());
  const Vec3 centre{0.01, 0.0, -0.02};
  w.add_clump(shape, centre, rotated(Quaternion{}, Vec3{0.3, 0.1, 0.2}), 0, 0.5);
  w.prepare();
  const double mass = w.clumps.mass[0], moment = w.clumps.inertia[0][1];
  const std::vector<Vec3> before = w.particles.position;
  std::vector<double> radii = w.particles.radius;
  for (double& r : radii) r *= 2.0;
  w.set_radii(radii);
  EXPECT_NEAR(w.clumps.mass[0] / mass, 8.0, 1e-12);
  EXPECT_NEAR(w.clumps.inertia[0][1] / moment, 32.0, 1e-12);
  EXPECT_EQ(w.clumps.scale[0], 1.0);
  // About its centroid: every member twice as far from it.
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_NEAR(norm(w.particles.position[i] - centre) / norm(before[i] - centre), 2.0, 1e-12);
  // Its members grow together or not at all.
  radii[1] *= 1.1;
  EXPECT_THROW(w.set_radii(radii), InputError);
}

namespace {

// A clump of two members of radius R, d = R apart, lying along the slope (+x downhill)
// on the floor y = 0, gravity tilted by θ; the floor and the grains of friction μ, no
// rolling resistance (a clump's shape resists rolling), no damping.
struct ClumpOnIncline {
  static constexpr double kRadius = 1e-3, kDistance = 1e-3;
  World world;

  ClumpOnIncline(double theta_deg, double friction_deg) {
    const double theta = from_degrees(theta_deg);
    world.settings.gravity = {kG * std::sin(theta), -kG * std::cos(theta), 0};
    world.settings.local_damping = 0.0;
    world.settings.threads = 1;
    world.add_material(table1(friction_deg, false));
    WallSurface floor;
    floor.friction_angle = from_degrees(friction_deg);
    floor.rolling = false;
    world.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}, floor));
    const std::uint32_t shape =
        world.add_clump_template(ClumpTemplate::from_members({{{0, 0, 0}, kRadius}, {{kDistance, 0, 0}, kRadius}}));
    world.add_clump(shape, {0, 0, 0});
    const double mass = world.clumps.mass[0];
    // At the static overlap of each member (half the weight's normal part on each).
    const double overlap = 0.5 * mass * kG * std::cos(theta) / wall_stiffness(kRadius);
    // The template's body x axis is the line of centres: place the centroid above the floor.
    world.clumps.position[0] = {0, kRadius - overlap, 0};
    world.clumps.orientation[0] = rotation_to_x(world.clumps.templates[0]);
    for (std::uint32_t k = 0; k < 2; ++k) world.particles.position[k] = world.clumps.member_position(0, k);
    world.settings.time_step = 0.05 * std::sqrt(sphere_mass(kRadius) / wall_stiffness(kRadius));
    world.prepare();
  }
  // The orientation that puts the template's line of centres along the fixed x axis.
  static Quaternion rotation_to_x(const ClumpTemplate& t) {
    const Vec3 axis = normalized(t.members[1].offset - t.members[0].offset);  // ±x of the body
    return axis.x > 0 ? Quaternion{} : Quaternion{0.0, {0, 0, 1}};            // a half turn about z if reversed
  }
  double x() const { return world.clumps.position[0].x; }
  double vx() const { return world.clumps.velocity[0].x; }
  double turn() const { return world.clumps.angular_velocity(0).z; }
};

}  // namespace

TEST(Clump, OnAnInclineItSticksBelowBothTheFrictionAndTheTippingAngle) {
  // tan 20° = 0.36 < tan 35° (no slip) and < (d/2)/R = 0.5 (no tip).
  ClumpOnIncline c(20.0, 35.0);
  c.world.run(20000);
  const double x1 = c.x();
  c.world.run(40000);
  // Moves only elastically (the shear springs), turns not at all.
  EXPECT_LT(std::abs(c.x() - x1), 1e-3 * ClumpOnIncline::kRadius);
  EXPECT_LT(std::abs(c.world.particles.rotation[0].z), 1e-3);
}

TEST(Clump, OnAnInclineItSlidesWithTheCoulombAccelerationWithoutTurning) {
  // tan 20° = 0.36 > tan 10° = 0.18 (slips) and < 0.5 (no tip).
  ClumpOnIncline c(20.0, 10.0);
  c.world.run(20000);
  const double t1 = c.world.time(), v1 = c.vx();
  c.world.run(20000);
  const double a = (c.vx() - v1) / (c.world.time() - t1);
  const double theta = from_degrees(20.0),
               expected = kG * (std::sin(theta) - std::tan(from_degrees(10.0)) * std::cos(theta));
  EXPECT_NEAR(a / expected, 1.0, 0.01);
  EXPECT_LT(std::abs(c.world.particles.rotation[0].z), 1e-3);
}

TEST(Clump, OnAnInclineItTipsOverItsLowerMemberBeyondTheTippingAngle) {
  // tan 30° = 0.58 > (d/2)/R = 0.5 (tips) and < tan 35° = 0.70 (no slip).
  // After 0.031 s (120,000 steps): turned forward, downhill, about −z (x towards −y),
  // and by far more than elastically — measured −0.176 rad at 30°, −0.049 rad at 27.5°,
  // against −3.9e-7 rad at 26°, just below the tipping angle (tan θ = 0.5 at 26.57°).
  ClumpOnIncline c(30.0, 35.0);
  c.world.run(120000);
  EXPECT_LT(c.world.particles.rotation[0].z, -0.1);
  EXPECT_LT(c.turn(), 0.0);
  ClumpOnIncline above(27.5, 35.0);
  above.world.run(120000);
  EXPECT_LT(above.world.particles.rotation[0].z, -0.02);
  ClumpOnIncline below(26.0, 35.0);
  below.world.run(120000);
  EXPECT_GT(below.world.particles.rotation[0].z, -1e-4);
}

TEST(Clump, AStateSavedMidRunResumesToTheSameBits) {
  ClumpOnIncline a(30.0, 35.0), b(30.0, 35.0);
  a.world.run(30000);
  const std::string path = fresh_temp_path("clump.state");
  b.world.run(10000);
  b.world.save_state(path);
  ClumpOnIncline c(30.0, 35.0);
  c.world.load_state(path);
  c.world.run(20000);
  EXPECT_EQ(c.world.state_hash(), a.world.state_hash());
  EXPECT_EQ(c.world.clumps.orientation[0].w, a.world.clumps.orientation[0].w);
}

TEST(Clump, AtRestOnALevelFloorItsUnbalancedForceIsTheBodysNotItsMembers) {
  ClumpOnIncline c(0.0, 35.0);
  c.world.settings.local_damping = 0.08;
  c.world.run(100000);
  // Each member's own resultant is not small — its wall force carries half the body's
  // weight, not its sphere's: measured 0.093 of the body's weight — but the body's is:
  // the ratio measured 1.1e-9 after 0.026 s.
  const Vec3 member = c.world.particles.force[0];
  EXPECT_GT(norm(member) / (c.world.clumps.mass[0] * kG), 0.05);
  EXPECT_LT(unbalanced_force_ratio(c.world), 1e-3);
  EXPECT_NEAR(coordination_number(c.world), 0.0, 0.0);  // one grain, no grain contact
}

// The critical time step of a body (body_time_step.hpp): the clump lying on the floor,
// both members pressed on it with stiffness K at r = (±a, −ρ, 0) from the centroid
// (ρ = R − δ/2, the arm to the contact point). The body translates at √(M/(2K)); its
// contacts' rotational stiffness is diag(2Kρ², 2Ka², 2Ka² + 2Kρ²) (a wall's K_t = K),
// about its principal axes — x the line of centres —, so its fastest turn has
// ω² = max of each over its moment. Both are below what its members alone would say
// (each a sphere of its own mass on its own contact).
TEST(Clump, ItsCriticalTimeStepIsThatOfItsBody) {
  ClumpOnIncline c(0.0, 35.0);
  World& w = c.world;
  w.run(1);
  ASSERT_EQ(w.wall_contacts.candidate_count(), 2u);
  const double k = w.wall_contacts.normal_stiffness[w.wall_contacts.slot_start[0]];
  ASSERT_NEAR(w.wall_contacts.normal_stiffness[w.wall_contacts.slot_start[1]], k, 1e-9 * k);
  const Vec3 arm = w.wall_contacts.contact_point[w.wall_contacts.slot_start[0]] - w.clumps.position[0];
  const double a = std::abs(arm.x), rho = std::abs(arm.y);
  ASSERT_NEAR(a, 0.5 * ClumpOnIncline::kDistance, 1e-9);
  const std::array<double, 3>& inertia = w.clumps.inertia[0];
  const double turn = std::max(
      {2 * k * rho * rho / inertia[0], 2 * k * a * a / inertia[1], (2 * k * a * a + 2 * k * rho * rho) / inertia[2]});
  const double body = std::min(std::sqrt(w.clumps.mass[0] / (2 * k)), 1.0 / std::sqrt(turn));
  const double r = ClumpOnIncline::kRadius;
  const double members =
      std::min(std::sqrt(w.particles.mass[0] / k), std::sqrt(1.0 / (w.particles.inverse_inertia[0] * k * r * r)));
  EXPECT_NEAR(estimate_critical_time_step(w), body, 1e-12 * body);
  // Measured 0.946: here the members' estimate would have been 6 % too long.
  EXPECT_LT(body, 0.97 * members);
}

// Grains that left a box are removed (World::remove_spheres): a clump goes with all its
// members, the others keep theirs where their bodies hold them, and a removal that
// would split a body is refused.
TEST(Clump, IsRemovedWithAllItsMembersAndTheOthersKeepTheirs) {
  World w;
  w.add_material(Material{});
  w.settings.gravity = {0, -kG, 0};
  w.settings.threads = 1;
  const std::uint32_t shape = w.add_clump_template(three_spheres());
  w.add_sphere({-5e-3, 0, 0}, 0.5e-3);
  for (int b = 0; b < 3; ++b) w.add_clump(shape, {4e-3 * b, 0, 0});
  w.add_sphere({15e-3, 0, 0}, 0.5e-3);
  w.domain = {{-2e-2, -2e-2, -2e-2}, {2e-2, 2e-2, 2e-2}, {false, false, false}};
  w.run(200);
  const Vec3 last_body = w.clumps.position[2];
  std::vector<std::uint8_t> split(w.particles.size(), 0);
  split[w.clumps.member[w.clumps.member_start[1]]] = 1;  // one member of clump 1 only
  EXPECT_THROW(w.remove_spheres(split), InputError);
  std::vector<std::uint8_t> gone(w.particles.size(), 0);
  for (std::uint32_t k = w.clumps.member_start[1]; k < w.clumps.member_start[2]; ++k) gone[w.clumps.member[k]] = 1;
  gone[0] = 1;  // the first sphere of its own
  EXPECT_EQ(w.remove_spheres(gone), 4u);
  ASSERT_EQ(w.clumps.size(), 2u);
  EXPECT_EQ(w.particles.size(), 7u);
  EXPECT_EQ(w.grain_count(), 3u);
  EXPECT_EQ(w.clumps.position[1].x, last_body.x);  // the third body is now the second
  for (std::size_t b = 0; b < w.clumps.size(); ++b)
    for (std::uint32_t k = w.clumps.member_start[b]; k < w.clumps.member_start[b + 1]; ++k) {
      EXPECT_EQ(w.clumps.body_of[w.clumps.member[k]], b);
      EXPECT_LT(norm(w.particles.position[w.clumps.member[k]] - w.clumps.member_position(b, k)), 1e-15);
    }
  w.run(200);  // and the World steps on: the bodies fall as one
  EXPECT_LT(w.clumps.position[1].y, 0.0);
  for (std::size_t b = 0; b < w.clumps.size(); ++b)
    for (std::uint32_t k = w.clumps.member_start[b]; k < w.clumps.member_start[b + 1]; ++k)
      EXPECT_LT(norm(w.particles.position[w.clumps.member[k]] - w.clumps.member_position(b, k)), 1e-15);
}
