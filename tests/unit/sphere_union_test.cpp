// The union of spheres in closed form (particles/sphere_union.hpp) against independent
// closed forms — the lens of two unequal spheres, two equal spheres as a solid of
// revolution — and against the line integral, which it replaces where no point lies
// inside three members; where three overlap pairwise the line integral is kept.
#include "sandwall/particles/sphere_union.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace sandwall;

namespace {

constexpr double kPi = std::numbers::pi;

double ball(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// The lens of two balls at distance d (|r1 − r2| < d < r1 + r2), as geometry books give
// it: π(r1 + r2 − d)²(d² + 2d(r1 + r2) − 3(r1 − r2)²)/(12d).
double lens(double r1, double r2, double d) {
  const double s = r1 + r2 - d;
  return kPi * s * s * (d * d + 2.0 * d * (r1 + r2) - 3.0 * (r1 - r2) * (r1 - r2)) / (12.0 * d);
}

double relative(double a, double b) { return std::abs(a - b) / std::abs(b); }

}  // namespace

TEST(SphereUnion, TwoUnequalSpheresAreTheBallsLessTheirLens) {
  const double r1 = 0.5e-3, r2 = 0.3e-3, d = 0.6e-3;
  const Vec3 axis = normalized(Vec3{0.3, -1.0, 0.7}), c1{2e-3, 1e-3, -4e-3};
  const std::vector<ClumpMember> members{{c1, r1}, {c1 + d * axis, r2}};
  ASSERT_TRUE(overlaps_are_pairwise(members));
  const UnionMassProperties exact = union_mass_properties(members);
  EXPECT_LT(relative(exact.volume, ball(r1) + ball(r2) - lens(r1, r2, d)), 1e-12);
  // The centroid lies on the line of centres; the inertia is that of a solid of
  // revolution about it: the line is an eigenvector, the two others equal.
  const Vec3 along = exact.centroid - c1;
  EXPECT_LT(norm(along - dot(along, axis) * axis), 1e-12 * d);
  const Matrix3& i = exact.inertia;
  const Vec3 ia{i[0][0] * axis.x + i[0][1] * axis.y + i[0][2] * axis.z,
                i[1][0] * axis.x + i[1][1] * axis.y + i[1][2] * axis.z,
                i[2][0] * axis.x + i[2][1] * axis.y + i[2][2] * axis.z};
  const double axial = dot(ia, axis);
  EXPECT_LT(norm(ia - axial * axis), 1e-12 * axial);
  // Against the line integral at 1,600² lines (its error ~1e-6, sphere_union.hpp).
  const UnionMassProperties lines = integrated_union_mass_properties(members, 1600);
  EXPECT_LT(relative(lines.volume, exact.volume), 3e-6);
  EXPECT_LT(norm(lines.centroid - exact.centroid), 1e-6 * d);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(lines.inertia[a][b], i[a][b], 1e-5 * axial) << a << b;
}

// Two equal spheres at distance d = 2a: half the union is the solid of revolution
// ∫_{-a}^{r} over u = z − a with profile ρ² = r² − u², so its moments integrate exactly.
TEST(SphereUnion, TwoEqualSpheresHaveTheMomentsOfTheirSolidOfRevolution) {
  const double r = 1.0e-3, a = 0.5e-3;
  const auto f1 = [&](double u) { return r * r * u - u * u * u / 3.0; };
  const auto f2 = [&](double u) {
    return std::pow(r, 4) * u - 2.0 * r * r * std::pow(u, 3) / 3.0 + std::pow(u, 5) / 5.0;
  };
  const auto fz2 = [&](double u) {  // ∫(r² − u²)(u + a)² du
    return r * r * (std::pow(u, 3) / 3.0 + a * u * u + a * a * u) -
           (std::pow(u, 5) / 5.0 + a * std::pow(u, 4) / 2.0 + a * a * std::pow(u, 3) / 3.0);
  };
  const double volume = 2.0 * kPi * (f1(r) - f1(-a));
  const double axial = kPi * (f2(r) - f2(-a));                                                // 2 × ∫ π ρ⁴/2
  const double transverse = 2.0 * (kPi / 4.0 * (f2(r) - f2(-a)) + kPi * (fz2(r) - fz2(-a)));  // 2 × ∫ (πρ⁴/4 + πρ²z²)
  const UnionMassProperties u = union_mass_properties({{{0, 0, -a}, r}, {{0, 0, a}, r}});
  EXPECT_LT(relative(u.volume, volume), 1e-12);
  EXPECT_LT(norm(u.centroid), 1e-15);
  EXPECT_LT(relative(u.inertia[2][2], axial), 1e-12);
  EXPECT_LT(relative(u.inertia[0][0], transverse), 1e-12);
  EXPECT_LT(relative(u.inertia[1][1], transverse), 1e-12);
  EXPECT_LT(std::abs(u.inertia[0][1]) + std::abs(u.inertia[0][2]) + std::abs(u.inertia[1][2]), 1e-12 * axial);
}

// A bent chain of three (the first and last apart): exact, and the line integral's
// within its error; given a metre from the origin, the moments do not cancel.
TEST(SphereUnion, AChainOfThreeIsExactWhereverItIsGiven) {
  const std::vector<ClumpMember> near{
      {{0, 0, 0}, 0.5e-3}, {{0.7e-3, 0, 0}, 0.4e-3}, {{1.1e-3, 0.5e-3, 0.1e-3}, 0.35e-3}};
  ASSERT_TRUE(overlaps_are_pairwise(near));
  std::vector<ClumpMember> far = near;
  for (ClumpMember& m : far) m.offset += Vec3{1.0, -0.8, 0.5};
  const UnionMassProperties a = union_mass_properties(near), b = union_mass_properties(far);
  const UnionMassProperties lines = integrated_union_mass_properties(near, 800);
  EXPECT_LT(relative(b.volume, a.volume), 1e-12);
  EXPECT_LT(norm(b.centroid - Vec3{1.0, -0.8, 0.5} - a.centroid), 1e-12);
  EXPECT_LT(relative(lines.volume, a.volume), 1e-5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(relative(b.inertia[k][k], a.inertia[k][k]), 1e-9);
    EXPECT_LT(relative(lines.inertia[k][k], a.inertia[k][k]), 3e-5);
  }
}

// Three that overlap pairwise may share points: the line integral, as it is.
TEST(SphereUnion, ThreeOverlappingPairwiseAreIntegrated) {
  const std::vector<ClumpMember> members{
      {{0, 0, 0}, 1.0e-3}, {{1.2e-3, 0, 0}, 0.8e-3}, {{0.4e-3, 0.9e-3, 0.3e-3}, 0.6e-3}};
  EXPECT_FALSE(overlaps_are_pairwise(members));
  const UnionMassProperties u = union_mass_properties(members, 400),
                            lines = integrated_union_mass_properties(members, 400);
  EXPECT_EQ(u.volume, lines.volume);
  EXPECT_EQ(u.inertia, lines.inertia);
  // Less than the sum of the balls, more than the largest.
  EXPECT_LT(u.volume, ball(1.0e-3) + ball(0.8e-3) + ball(0.6e-3));
  EXPECT_GT(u.volume, ball(1.0e-3));
}

// A member inside another (a file may hold one) adds nothing: the union is the larger
// ball, also where the two are concentric.
TEST(SphereUnion, AMemberInsideAnotherAddsNothing) {
  for (const double d : {0.0, 0.2e-3}) {
    const UnionMassProperties u = union_mass_properties({{{0, 0, 0}, 0.3e-3}, {{d, 0, 0}, 0.6e-3}});
    EXPECT_LT(relative(u.volume, ball(0.6e-3)), 1e-12) << d;
    EXPECT_LT(norm(u.centroid - Vec3{d, 0, 0}), 1e-15) << d;
    EXPECT_LT(relative(u.inertia[0][0], 0.4 * ball(0.6e-3) * 0.36e-6), 1e-12) << d;
  }
}
