// Average stress of a loaded regular packing (paper eq. 8): a simple cubic
// lattice of equal frictionless spheres squeezed between six walls gives a
// symmetric, diagonal, isotropic stress equal to the closed form
//   σ = F·[(n−1)·a + 2R − U_w]·n² / V,
// F the contact force, a the centre spacing, U_w the wall overlap (the contact
// point lies mid-overlap, docs/physics.md), and the boundary traction F·n²/A on each wall.
#include <gtest/gtest.h>

#include "sandwall/analysis/stress_tensor.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

TEST(Stress, RegularPackingUnderIsotropicLoadIsSymmetricDiagonalAndExact) {
  const int n = 4;
  const double r = 1e-3, overlap = 2e-6;
  const double force = pair_stiffness(r, r) * overlap;
  const double wall_overlap = force / wall_stiffness(r);  // same force at the walls: equilibrium
  const double a = 2 * r - overlap;
  const double side = 2 * (r - wall_overlap) + (n - 1) * a;
  World world;
  world.settings.local_damping = 0.0;
  world.settings.time_step = 1e-8;
  world.settings.threads = 1;
  world.add_material(table1(0.0, false));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double offset = r - wall_overlap;
        world.add_sphere({offset + i * a, offset + j * a, offset + k * a}, r);
      }
  const WallSurface smooth{0.0, false, 2.0, false};
  world.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}, smooth));
  world.add_wall(make_plane_wall("x+", {side, 0, 0}, {-1, 0, 0}, smooth));
  world.add_wall(make_plane_wall("y-", {0, 0, 0}, {0, 1, 0}, smooth));
  world.add_wall(make_plane_wall("y+", {0, side, 0}, {0, -1, 0}, smooth));
  world.add_wall(make_plane_wall("z-", {0, 0, 0}, {0, 0, 1}, smooth));
  world.add_wall(make_plane_wall("z+", {0, 0, side}, {0, 0, -1}, smooth));
  world.prepare();
  world.step();
  ASSERT_EQ(world.contact_count(), static_cast<std::size_t>(3 * n * n * (n - 1)));

  const double volume = side * side * side;
  const Tensor3 s = average_stress(world, volume);
  const double expected = force * ((n - 1) * a + 2 * r - wall_overlap) * n * n / volume;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s[i][i], expected, 1e-9 * expected) << "σ" << i << i;
    for (int j = 0; j < 3; ++j)
      if (i != j) {
        EXPECT_NEAR(s[i][j], 0.0, 1e-12 * expected) << "σ" << i << j;
        EXPECT_NEAR(s[i][j], s[j][i], 1e-12 * expected);
      }
  }
  // The walls carry the same traction.
  const double traction = world.walls[1].force.x / (side * side);  // the x+ wall is pushed towards +x
  EXPECT_NEAR(traction, force * n * n / (side * side), 1e-9 * traction);
  EXPECT_NEAR(world.walls[0].force.x, -world.walls[1].force.x, 1e-9 * traction * side * side);
}
