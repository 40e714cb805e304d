// The grains touching a wall, found from the wall's contacts: each once, those within
// the stretch of x asked for, their mean displacement and rotation.
#include "sandwall/analysis/wall_contact_slip.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

TEST(WallContactSlip, MeanDisplacementOfTheGrainsOnTheFloorWithinAStretch) {
  World w;
  settings_for_placed_contacts(w);
  const double r = 0.5e-3, sink = 1e-6;     // resting on the floor y = 0 with a small overlap
  w.add_sphere({1e-3, r - sink, 0.0}, r);   // on the floor, in the stretch
  w.add_sphere({4e-3, r - sink, 0.0}, r);   // on the floor, in the stretch
  w.add_sphere({7e-3, 3 * r, 0.0}, r);      // in the stretch, above the floor
  w.add_sphere({12e-3, r - sink, 0.0}, r);  // on the floor, past the stretch
  const std::size_t floor = w.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  w.add_wall(make_plane_wall("side", {-1e-3, 0, 0}, {1, 0, 0}));  // touches nobody
  w.prepare();
  w.step();  // the contacts are found; the grains barely move in 1 ns
  ParticleStore& p = w.particles;
  p.displacement[0].x = 1e-3;
  p.displacement[1].x = 3e-3;
  p.displacement[2].x = 50e-3;
  p.displacement[3].x = 90e-3;
  p.rotation[0].z = -0.2;
  p.rotation[1].z = -0.6;
  p.rotation[2].z = 5.0;

  const TouchingGrains t = touching_grains(w, floor, 0.0, 10e-3);
  EXPECT_EQ(t.grains, 2u);
  EXPECT_DOUBLE_EQ(t.mean_displacement_x, 2e-3);
  EXPECT_DOUBLE_EQ(t.mean_rotation_z, -0.4);
  const TouchingGrains all = touching_grains(w, floor, -1.0, 1.0);
  EXPECT_EQ(all.grains, 3u);
  EXPECT_DOUBLE_EQ(all.mean_displacement_x, (1e-3 + 3e-3 + 90e-3) / 3.0);
  const TouchingGrains none = touching_grains(w, floor + 1, -1.0, 1.0);
  EXPECT_EQ(none.grains, 0u);
  EXPECT_EQ(none.mean_displacement_x, 0.0);
}
