// The clump template's mass properties of a union of spheres against closed forms:
// one sphere, and two overlapping equal spheres (the solid of revolution whose profile
// squared is a polynomial on each side of the plane between them, so that its volume
// and moments integrate exactly); the template's frame (centroid, principal axes)
// independent of where and how the members were given; and the refusals.
#include "sandwall/particles/clump_template.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sandwall/core/error.hpp"

using namespace sandwall;

namespace {

constexpr double kPi = std::numbers::pi;

// ∫_{-a}^{r} (r² − u²)^n du for n = 1, 2 and ∫ (r² − u²)(u + a)² du: the pieces of the
// half of two spheres at distance d = 2a above their mid-plane (u = z − a).
double p1(double r, double a) {
  auto f = [r](double u) { return r * r * u - u * u * u / 3.0; };
  return f(r) - f(-a);
}
double p2(double r, double a) {
  auto f = [r](double u) { return std::pow(r, 4) * u - 2.0 * r * r * u * u * u / 3.0 + std::pow(u, 5) / 5.0; };
  return f(r) - f(-a);
}
double p_z2(double r, double a) {
  // (r² − u²)(u + a)² = (r² − u²)(u² + 2au + a²)
  auto f = [r, a](double u) {
    return r * r * (u * u * u / 3.0 + a * u * u + a * a * u) -
           (std::pow(u, 5) / 5.0 + a * std::pow(u, 4) / 2.0 + a * a * u * u * u / 3.0);
  };
  return f(r) - f(-a);
}

}  // namespace

TEST(ClumpTemplate, OneSphereIsTheSphere) {
  const double r = 0.4e-3;
  const ClumpTemplate t = ClumpTemplate::from_members({{{1e-3, -2e-3, 0.5e-3}, r}});
  const double v = 4.0 / 3.0 * kPi * r * r * r;
  // The midpoint rule's error at the silhouette at the default 800² lines: measured
  // 1.9e-6 of the volume and 2.4e-6 / 4.7e-6 of the moments (n^-2: 4× at 400² lines).
  EXPECT_NEAR(t.volume / v, 1.0, 4e-6);
  for (double moment : t.principal_inertia) EXPECT_NEAR(moment / (0.4 * v * r * r), 1.0, 1e-5);
  EXPECT_NEAR(t.equivalent_diameter / (2.0 * r), 1.0, 2e-6);
  EXPECT_NEAR(norm(t.members[0].offset) / r, 0.0, 1e-6);  // the body frame's origin at its centre
}

TEST(ClumpTemplate, TwoOverlappingSpheresAreTheirUnionNotTheirSum) {
  const double r = 1.0e-3, d = 1.0e-3, a = 0.5 * d;
  // Given along a slanted line, off the origin: the template finds the frame.
  const Vec3 axis = normalized(Vec3{1.0, 2.0, -0.5}), middle{3e-3, -1e-3, 2e-3};
  const ClumpTemplate t = ClumpTemplate::from_members({{middle - (0.5 * d) * axis, r}, {middle + (0.5 * d) * axis, r}});
  const double volume = 2.0 * kPi * p1(r, a);
  const double lens = kPi * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
  ASSERT_NEAR(volume, 2.0 * 4.0 / 3.0 * kPi * r * r * r - lens, 1e-9 * volume);  // the two closed forms agree
  const double axial = 2.0 * kPi / 2.0 * p2(r, a);                               // ∫ π ρ⁴/2 dz
  const double transverse = 2.0 * (kPi / 4.0 * p2(r, a) + kPi * p_z2(r, a));     // ∫ (π ρ⁴/4 + π ρ² z²) dz
  // Measured along z: 2.2e-6 of the volume, 5.3e-6 / 2.3e-6 of the moments; here along a
  // slanted line, the same error order.
  EXPECT_NEAR(t.volume / volume, 1.0, 1e-5);
  EXPECT_NEAR(t.principal_inertia[0] / axial, 1.0, 2e-5);
  EXPECT_NEAR(t.principal_inertia[1] / transverse, 1.0, 2e-5);
  EXPECT_NEAR(t.principal_inertia[2] / transverse, 1.0, 2e-5);
  // The smallest moment's axis is the line of centres: the members on the body's x axis.
  for (const ClumpMember& m : t.members) {
    EXPECT_NEAR(std::abs(m.offset.x) / a, 1.0, 1e-5);
    EXPECT_NEAR(std::hypot(m.offset.y, m.offset.z) / a, 0.0, 1e-4);
  }
  // x_given = centroid + R·x_body.
  const Matrix3& rot = t.rotation;
  for (std::size_t i = 0; i < 2; ++i) {
    const Vec3 b = t.members[i].offset;
    const Vec3 given{t.centroid.x + rot[0][0] * b.x + rot[0][1] * b.y + rot[0][2] * b.z,
                     t.centroid.y + rot[1][0] * b.x + rot[1][1] * b.y + rot[1][2] * b.z,
                     t.centroid.z + rot[2][0] * b.x + rot[2][1] * b.y + rot[2][2] * b.z};
    EXPECT_LT(std::min(norm(given - (middle - a * axis)), norm(given - (middle + a * axis))), 1e-8);
  }
}

TEST(ClumpTemplate, ItsMassPropertiesDoNotDependOnTheFrameTheMembersAreGivenIn) {
  const std::vector<ClumpMember> given{
      {{0, 0, 0}, 1.0e-3}, {{1.2e-3, 0, 0}, 0.8e-3}, {{0.4e-3, 0.9e-3, 0.3e-3}, 0.6e-3}};
  // Turned by 40° about (1, 1, 1) and moved.
  const double c = std::cos(0.7), s = std::sin(0.7);
  const Vec3 u = normalized(Vec3{1, 1, 1});
  std::vector<ClumpMember> turned;
  for (const ClumpMember& m : given) {
    const Vec3 p = m.offset;
    const Vec3 q = c * p + s * cross(u, p) + (1.0 - c) * dot(u, p) * u;  // Rodrigues
    turned.push_back({q + Vec3{5e-3, -7e-3, 1e-3}, m.radius});
  }
  const ClumpTemplate a = ClumpTemplate::from_members(given), b = ClumpTemplate::from_members(turned);
  EXPECT_NEAR(b.volume / a.volume, 1.0, 1e-5);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(b.principal_inertia[k] / a.principal_inertia[k], 1.0, 3e-5);
  EXPECT_LT(a.principal_inertia[0], a.principal_inertia[1]);
  EXPECT_LT(a.principal_inertia[1], a.principal_inertia[2]);
  // The members' distances are kept in the body frame, and its origin is the union's
  // centroid: the members' volume-weighted mean is near it (not exactly: overlaps).
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_NEAR(norm(a.members[i].offset - a.members[j].offset), norm(given[i].offset - given[j].offset), 1e-12);
}

TEST(ClumpTemplate, ShapesThatAreNotOneBodyAreRefused) {
  auto refused = [](const std::vector<ClumpMember>& members, const std::string& words) {
    try {
      ClumpTemplate::from_members(members);
      ADD_FAILURE() << "accepted; expected: " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  refused({}, "no member");
  refused({{{0, 0, 0}, 1e-3}, {{0.2e-3, 0, 0}, 0.5e-3}}, "member 2 lies wholly inside member 1");
  refused({{{0, 0, 0}, 1e-3}, {{0, 0, 0}, 1e-3}}, "lies wholly inside");
  refused({{{0, 0, 0}, 1e-3}, {{3e-3, 0, 0}, 1e-3}}, "member 2 touches none");
  refused({{{0, 0, 0}, 0.0}}, "member 1 has radius 0");
  refused({{{0, 0, 0}, std::nan("")}}, "positive, finite radius");
}
