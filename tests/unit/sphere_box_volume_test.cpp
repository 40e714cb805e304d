// The volume of a sphere inside a box against closed forms: whole, cut by one, two
// and three planes through the centre (1/2, 1/4, 1/8), a spherical cap, and a sphere
// cut by an off-centre slab; the disk–rectangle area against a quarter disk and a
// circular segment.
#include "sandwall/analysis/sphere_box_volume.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace sandwall;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kBig = 1.0;  // m, far beyond the sphere
const double r = 0.3e-3;
const double sphere = 4.0 / 3.0 * kPi * r * r * r;
// The Gauss–Legendre pieces are smooth: 1e-12 relative is what is left.
constexpr double kRelative = 1e-12;
}  // namespace

TEST(SphereBoxVolume, DiskRectangleAreaClosedForms) {
  EXPECT_NEAR(disk_rectangle_area(1.0, -2, 2, -2, 2), kPi, 1e-15);
  EXPECT_NEAR(disk_rectangle_area(1.0, 0, 2, 0, 2), kPi / 4.0, 1e-15);
  // Segment cut at x = 0.5: r²·acos(d/r) − d·√(r² − d²).
  EXPECT_NEAR(disk_rectangle_area(1.0, 0.5, 2, -2, 2), std::acos(0.5) - 0.5 * std::sqrt(0.75), 1e-15);
  // A square inside the disk is the square.
  EXPECT_NEAR(disk_rectangle_area(1.0, -0.5, 0.2, -0.3, 0.6), 0.7 * 0.9, 1e-15);
}

TEST(SphereBoxVolume, WholeHalfQuarterEighth) {
  const Vec3 c{1e-3, 2e-3, 3e-3};
  EXPECT_NEAR(sphere_box_volume(c, r, c - Vec3{kBig, kBig, kBig}, c + Vec3{kBig, kBig, kBig}), sphere,
              kRelative * sphere);
  EXPECT_NEAR(sphere_box_volume(c, r, {c.x, -kBig, -kBig}, {kBig, kBig, kBig}), sphere / 2, kRelative * sphere);
  EXPECT_NEAR(sphere_box_volume(c, r, {c.x, c.y, -kBig}, {kBig, kBig, kBig}), sphere / 4, kRelative * sphere);
  EXPECT_NEAR(sphere_box_volume(c, r, {c.x, c.y, c.z}, {kBig, kBig, kBig}), sphere / 8, kRelative * sphere);
  EXPECT_NEAR(sphere_box_volume(c, r, {c.x + r, -kBig, -kBig}, {kBig, kBig, kBig}), 0.0, kRelative * sphere);
}

TEST(SphereBoxVolume, CapsAlongEveryAxis) {
  const Vec3 c{0, 0, 0};
  const double h = 0.37 * r;  // cap height
  const double cap = kPi * h * h * (3 * r - h) / 3.0;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 lo{-kBig, -kBig, -kBig};
    lo[axis] = r - h;
    EXPECT_NEAR(sphere_box_volume(c, r, lo, {kBig, kBig, kBig}), cap, kRelative * sphere) << axis;
  }
  // A slab |x| ≤ d through the centre: the sphere less two caps of height r − d.
  const double d = 0.41 * r, hc = r - d;
  const double two_caps = 2.0 * kPi * hc * hc * (3 * r - hc) / 3.0;
  EXPECT_NEAR(sphere_box_volume(c, r, {-d, -kBig, -kBig}, {d, kBig, kBig}), sphere - two_caps, kRelative * sphere);
}

TEST(SphereBoxVolume, BoxesTilingSpaceSumToTheSphere) {
  // Eight cells around an off-centre point partition space: their volumes add up.
  const Vec3 c{0.1e-3, -0.05e-3, 0.07e-3}, p{0.02e-3, 0.11e-3, -0.13e-3};
  double sum = 0.0;
  for (int k = 0; k < 8; ++k) {
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      const bool upper = (k >> a) & 1;
      lo[a] = upper ? p[a] : -kBig;
      hi[a] = upper ? kBig : p[a];
    }
    sum += sphere_box_volume(c, r, lo, hi);
  }
  EXPECT_NEAR(sum, sphere, kRelative * sphere);
}
