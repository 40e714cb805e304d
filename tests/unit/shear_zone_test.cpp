// Shear zone thickness on synthetic rotation profiles, and the principal orientation
// of a hand-built contact fabric.
#include "sandwall/analysis/shear_zone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

TEST(ShearZone, ThicknessIsTheRunAboveFivePercentOfTheLargestRotation) {
  // Cells 1 mm high, centres at 0.5, 1.5, …: |ω| decays from the wall as 0.5^k.
  std::vector<ProfilePoint> profile;
  for (int k = 0; k < 20; ++k) profile.push_back({(k + 0.5) * 1e-3, -0.4 * std::pow(0.5, k)});
  // 0.5^k ≥ 0.05 for k ≤ 4: cells 0–4, from 0 to 5 mm.
  EXPECT_NEAR(shear_zone_thickness(profile, 1e-3), 5e-3, 1e-15);
  // A rotating band away from the wall, with a quiet cell between it and a stray one.
  std::vector<ProfilePoint> band;
  for (int k = 0; k < 20; ++k) {
    double w = 0.0;
    if (k >= 6 && k <= 9) w = 0.2;
    if (k == 3) w = 0.1;  // above 5 % but not contiguous with the band
    band.push_back({(k + 0.5) * 1e-3, w});
  }
  EXPECT_NEAR(shear_zone_thickness(band, 1e-3), 4e-3, 1e-15);
  EXPECT_EQ(shear_zone_thickness(std::vector<ProfilePoint>(5, {0.0, 0.0}), 1e-3), 0.0);
}

TEST(ShearZone, PrincipalOrientationOfAKnownFabric) {
  // Pairs of spheres along 155° in x–y carrying a large force, and along 65° a small
  // one: the major direction is 155°, and the bins hold each family's force.
  World w;
  w.settings.threads = 1;
  w.add_material(table1(0.0, false));
  const double r = 1e-3;
  const auto pair_along = [&](double deg, double overlap, const Vec3& at) {
    const double a = deg * std::numbers::pi / 180.0;
    const Vec3 n{std::cos(a), std::sin(a), 0.0};
    w.add_sphere(at, r);
    w.add_sphere(at + (2 * r - overlap) * n, r);
  };
  pair_along(155.0, 4e-6, {0, 0, 0});
  pair_along(155.0, 4e-6, {0, 0, 10e-3});
  pair_along(65.0, 1e-6, {20e-3, 0, 0});
  w.prepare();
  w.step();
  ASSERT_EQ(w.contact_count(), 3u);
  const ForceFabric f = contact_force_fabric(w, 18);
  EXPECT_NEAR(f.principal_orientation_deg, 155.0, 1e-6);
  EXPECT_EQ(f.count[15], 2);  // [150°, 160°)
  EXPECT_EQ(f.count[6], 1);   // [60°, 70°)
  EXPECT_NEAR(f.mean_normal_force[15], pair_stiffness(r, r) * 4e-6, 1e-3 * pair_stiffness(r, r) * 4e-6);
  // Over a stretch of x, only the pairs whose midpoint lies in it: the 65° pair at
  // x ≈ 20 mm alone, or the two 155° pairs near x = 0 (midpoints at x ≈ −0.9 mm).
  const ForceFabric far = contact_force_fabric(w, 18, 10e-3, 30e-3);
  EXPECT_NEAR(far.principal_orientation_deg, 65.0, 1e-6);
  EXPECT_EQ(far.count[6], 1);
  EXPECT_EQ(far.count[15], 0);
  const ForceFabric near = contact_force_fabric(w, 18, -5e-3, 5e-3);
  EXPECT_NEAR(near.principal_orientation_deg, 155.0, 1e-6);
  EXPECT_EQ(near.count[15], 2);
  EXPECT_EQ(near.count[6], 0);
  const ForceFabric none = contact_force_fabric(w, 18, 40e-3, 50e-3);
  EXPECT_EQ(none.principal_orientation_deg, 0.0);
  for (int c : none.count) EXPECT_EQ(c, 0);
}
