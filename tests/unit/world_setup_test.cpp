// A World refuses before its first step what would fail in it, naming what is wrong:
// a radius that is no size in metres, two spheres on one centre, two past the blow-up
// guard. Each of them was reported as "the time step is probably too large".
#include <gtest/gtest.h>

#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/world/world.hpp"
#include "test_support.hpp"

using namespace sandwall;

namespace {

World two_spheres(const Vec3& second, double r_first = 1e-3, double r_second = 1e-3) {
  World w;
  w.settings.threads = 1;
  w.add_material(sandwall::testing::table1());
  w.add_sphere({0.0, 0.0, 0.0}, r_first);
  w.add_sphere(second, r_second);
  return w;
}

std::string refusal(World w) {
  try {
    w.prepare();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(WorldSetup, ARadiusBelowANanometreIsRefusedAsNoSizeInMetres) {
  const std::string msg = refusal(two_spheres({1e-3, 0.0, 0.0}, 1e-30));
  EXPECT_NE(msg.find("sphere 0 has a radius of 1e-30 m: radii are in metres"), std::string::npos) << msg;
}

TEST(WorldSetup, SpheresOnOneCentreAreNamed) {
  const std::string msg = refusal(two_spheres({0.0, 0.0, 0.0}));
  EXPECT_NE(msg.find("spheres 0 and 1 have the same centre (0, 0, 0) m"), std::string::npos) << msg;
}

TEST(WorldSetup, AnOverlapPastTheGuardIsRefusedAndOneBelowItAccepted) {
  // Centres 1.4 mm apart, radii 1 mm: an overlap of 0.6 of the radius (the guard: 0.5).
  std::string msg = refusal(two_spheres({1.4e-3, 0.0, 0.0}));
  EXPECT_NE(msg.find("spheres 0 and 1 overlap by 60 % of the smaller radius before the first step"), std::string::npos)
      << msg;
  EXPECT_EQ(refusal(two_spheres({1.6e-3, 0.0, 0.0})), "accepted");  // 0.4 of the radius
}
