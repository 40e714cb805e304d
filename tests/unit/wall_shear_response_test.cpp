// The derived quantities of a wall shear curve on a synthetic series with known
// answers: peak and its displacement, residual mean and range over the stated
// window, final volumetric strain; an unreachable residual window is an error.
#include "sandwall/analysis/wall_shear_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sandwall/core/error.hpp"

using namespace sandwall;

TEST(WallShearResponse, PeakResidualAndDilationOfAKnownCurve) {
  // φw rises linearly to 0.8 rad at u = 0.5 mm, falls to 0.6 rad at 2 mm, then
  // alternates 0.6 ± 0.01 rad; εv = u/10 (per metre).
  std::vector<WallShearPoint> s;
  for (int k = 0; k <= 700; ++k) {
    const double u = k * 1e-5;
    double phi = u <= 0.5e-3 ? 0.8 * u / 0.5e-3 : (u <= 2e-3 ? 0.8 - 0.2 * (u - 0.5e-3) / 1.5e-3 : 0.6);
    if (u > 2e-3) phi += (k % 2 == 0 ? 0.01 : -0.01);
    s.push_back({u, phi, u / 10.0});
  }
  const WallShearResponse r = analyse_wall_shear(s, 3e-3);
  EXPECT_DOUBLE_EQ(r.peak_friction, 0.8);
  EXPECT_NEAR(r.displacement_at_peak, 0.5e-3, 1e-12);
  EXPECT_EQ(r.residual_points, 401);  // u = 3.00 … 7.00 mm
  // 201 even and 200 odd records: mean 0.6 + 0.01/401.
  EXPECT_NEAR(r.residual_friction, 0.6 + 0.01 / 401.0, 1e-12);
  EXPECT_NEAR(r.residual_min, 0.59, 1e-12);
  EXPECT_NEAR(r.residual_max, 0.61, 1e-12);
  EXPECT_NEAR(r.final_volumetric_strain, 7e-4, 1e-15);
}

TEST(WallShearResponse, ResidualWindowBeyondTheSeriesIsAnError) {
  const std::vector<WallShearPoint> s{{0.0, 0.1, 0.0}, {1e-3, 0.5, 0.01}};
  EXPECT_THROW(analyse_wall_shear(s, 2e-3), InputError);
  EXPECT_THROW(analyse_wall_shear({}, 0.0), InputError);
}

// A single burst above a broad peak: the raw maximum is the burst, the window mean
// (0.2 mm wide, 21 records) is the broad peak, found at its centre.
TEST(WallShearResponse, WindowMeanFindsTheBroadPeakNotABurst) {
  std::vector<WallShearPoint> s;
  for (int k = 0; k <= 400; ++k) {
    const double u = k * 1e-5;
    double phi = 0.8 - 4e5 * (u - 1e-3) * (u - 1e-3);  // broad peak 0.8 rad at 1 mm
    if (k == 300) phi = 1.2;                           // a burst at 3 mm
    s.push_back({u, phi, 0.0});
  }
  const WallShearResponse raw = analyse_wall_shear(s, 2e-3, 0.0);
  EXPECT_DOUBLE_EQ(raw.peak_friction, 1.2);
  const WallShearResponse r = analyse_wall_shear(s, 2e-3, 0.2e-3);
  EXPECT_NEAR(r.displacement_at_peak, 1e-3, 1e-9);
  // The mean of the 21 records of the parabola within ±0.1 mm:
  double expected = 0.0;
  for (int j = -10; j <= 10; ++j) expected += 0.8 - 4e5 * (j * 1e-5) * (j * 1e-5);
  EXPECT_NEAR(r.peak_friction, expected / 21.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.raw_peak_friction, 1.2);
}
