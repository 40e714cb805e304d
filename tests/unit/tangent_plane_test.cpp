#include "sandwall/contact/tangent_plane.hpp"

#include <gtest/gtest.h>

using namespace sandwall;

TEST(TangentPlane, RotateBetweenMapsNormalsAndKeepsLength) {
  const Vec3 from = normalized({0.3, 0.9, -0.2});
  const Vec3 to = normalized({0.35, 0.88, -0.15});
  const Vec3 v = tangential_part({1.0, -0.5, 2.0}, from);
  const Vec3 r = rotate_between(v, from, to);
  EXPECT_NEAR(norm(r), norm(v), 1e-15 * norm(v));
  EXPECT_NEAR(dot(r, to), 0.0, 1e-15 * norm(v));
  const Vec3 image = rotate_between(from, from, to);
  EXPECT_NEAR(norm(image - to), 0.0, 1e-15);
}

TEST(TangentPlane, RotationAboutNormalIsExactlyOrthogonal) {
  const Vec3 n{0, 0, 1};
  const Vec3 v{2.0, 1.0, 0.0};
  const double angle = 1e-3;
  const Vec3 r = rotate_about_normal(v, n, angle);
  EXPECT_NEAR(norm(r), norm(v), 1e-15 * norm(v));
  // By 2·atan(angle/2), counter-clockwise about n.
  const double expected = 2.0 * std::atan(angle / 2.0);
  EXPECT_NEAR(std::atan2(r.y, r.x) - std::atan2(v.y, v.x), expected, 1e-15);
}
