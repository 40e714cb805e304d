// Cell averages on hand-built packings with known answers: a loaded simple cubic
// packing (stress of eq. 8 in closed form, exact solid volume with the wall caps
// removed, void ratio), prescribed displacements and rotations (their means), a
// periodic image reaching into a cell, and the couple stress of one rolling contact.
#include "sandwall/analysis/cell_average.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kPi = std::numbers::pi;

// n³ equal frictionless spheres squeezed between six walls (as in stress_test.cpp).
struct Lattice {
  World world;
  int n = 4;
  double r = 1e-3, overlap = 2e-6, force = 0, wall_overlap = 0, a = 0, side = 0;
};

Lattice loaded_lattice() {
  Lattice l;
  l.force = pair_stiffness(l.r, l.r) * l.overlap;
  l.wall_overlap = l.force / wall_stiffness(l.r);
  l.a = 2 * l.r - l.overlap;
  l.side = 2 * (l.r - l.wall_overlap) + (l.n - 1) * l.a;
  World& w = l.world;
  w.settings.local_damping = 0.0;
  w.settings.time_step = 1e-8;
  w.settings.threads = 1;
  w.add_material(table1(0.0, false));
  const double offset = l.r - l.wall_overlap;
  for (int i = 0; i < l.n; ++i)
    for (int j = 0; j < l.n; ++j)
      for (int k = 0; k < l.n; ++k) w.add_sphere({offset + i * l.a, offset + j * l.a, offset + k * l.a}, l.r);
  const WallSurface smooth{0.0, false, 2.0, false};
  const double s = l.side;
  w.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}, smooth));
  w.add_wall(make_plane_wall("x+", {s, 0, 0}, {-1, 0, 0}, smooth));
  w.add_wall(make_plane_wall("y-", {0, 0, 0}, {0, 1, 0}, smooth));
  w.add_wall(make_plane_wall("y+", {0, s, 0}, {0, -1, 0}, smooth));
  w.add_wall(make_plane_wall("z-", {0, 0, 0}, {0, 0, 1}, smooth));
  w.add_wall(make_plane_wall("z+", {0, 0, s}, {0, 0, -1}, smooth));
  w.prepare();
  w.step();
  return l;
}

}  // namespace

TEST(CellAverage, LoadedLatticeStressSolidVolumeAndVoidRatio) {
  const Lattice l = loaded_lattice();
  const CellAverage c = average_cell(l.world, {0, 0, 0}, {l.side, l.side, l.side});
  const double volume = l.side * l.side * l.side;
  EXPECT_EQ(c.spheres, static_cast<std::size_t>(l.n * l.n * l.n));
  // Eq. 8 summed over every sphere and its contacts: σ = F·[(n−1)a + 2R − U_w]·n²/V.
  const double expected = l.force * ((l.n - 1) * l.a + 2 * l.r - l.wall_overlap) * l.n * l.n / volume;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(c.stress[i][j], i == j ? expected : 0.0, 1e-9 * expected) << i << j;
  // V_s: every sphere, less a cap of height U_w at each of the 6n² wall contacts
  // (caps at perpendicular faces of a corner sphere do not meet).
  const double h = l.wall_overlap;
  const double cap = kPi * h * h * (3 * l.r - h) / 3.0;
  const double solid = l.n * l.n * l.n * 4.0 / 3.0 * kPi * l.r * l.r * l.r - 6 * l.n * l.n * cap;
  EXPECT_NEAR(c.solid_volume, solid, 1e-12 * solid);
  EXPECT_NEAR(c.void_ratio, volume / solid - 1.0, 1e-11);
  for (const auto& row : c.couple_stress)
    for (double v : row) EXPECT_EQ(v, 0.0);  // frictionless, no rolling: no moments
}

TEST(CellAverage, MeansOfTheSpheresWhoseCentresLieInTheCell) {
  Lattice l = loaded_lattice();
  ParticleStore& p = l.world.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.displacement[i] = {2.0 * p.position[i].x, 0.0, -p.position[i].y};
    p.rotation[i] = {0.0, 0.0, 1e3 * p.position[i].z};
  }
  // The lower half in x: the first two layers, centres at x = offset and offset + a.
  const Vec3 lo{0, 0, 0}, hi{0.5 * l.side, l.side, l.side};
  const CellAverage c = average_cell(l.world, lo, hi);
  EXPECT_EQ(c.spheres, static_cast<std::size_t>(2 * l.n * l.n));
  const double offset = l.r - l.wall_overlap;
  const double mean_x = offset + 0.5 * l.a, mean_yz = offset + 1.5 * l.a;
  EXPECT_NEAR(c.displacement.x, 2.0 * mean_x, 1e-15);
  EXPECT_NEAR(c.displacement.z, -mean_yz, 1e-15);
  EXPECT_NEAR(c.rotation.z, 1e3 * mean_yz, 1e-12);
}

TEST(CellAverage, PeriodicImageReachesIntoTheCell) {
  World w;
  w.settings.threads = 1;
  w.add_material(table1());
  const double r = 0.5e-3, width = 4e-3;
  w.add_sphere({1e-3, 1e-3, 0.2e-3}, r);  // reaches below z = 0: its image pokes in at the top
  w.domain = {{0, 0, 0}, {5e-3, 5e-3, width}, {false, false, true}};
  const double sphere = 4.0 / 3.0 * kPi * r * r * r;
  const CellAverage whole = average_cell(w, {0, 0, 0}, {5e-3, 5e-3, width});
  EXPECT_NEAR(whole.solid_volume, sphere, 1e-12 * sphere);
  const CellAverage top = average_cell(w, {0, 0, width - 0.5e-3}, {5e-3, 5e-3, width});
  const double h = r - 0.2e-3;  // the image's cap inside the top slab
  EXPECT_NEAR(top.solid_volume, kPi * h * h * (3 * r - h) / 3.0, 1e-12 * sphere);
  EXPECT_EQ(top.spheres, 0u);
}

// Two frictionless spheres with rolling resistance, turned against each other: the
// contact carries a pure rolling moment M (no tangential force, so the torque on B is
// M), and a cell holding only B has m = (1/V)·(x_c − x_B) ⊗ M.
TEST(CellAverage, CoupleStressOfOneRollingContact) {
  World w;
  w.settings.threads = 1;
  w.settings.local_damping = 0.0;
  w.settings.time_step = 1e-8;
  w.add_material(table1(0.0, true));
  const double r = 1e-3, gap = 1.999e-3;
  w.add_sphere({0, 0, 0}, r);
  w.add_sphere({gap, 0, 0}, r);
  w.prepare();
  w.particles.angular_velocity[1] = {0, 0, 10.0};
  w.run(3);
  const Vec3 m = w.pairs.torque_on_second[0];
  ASSERT_GT(std::abs(m.z), 0.0);
  const Vec3 lo{0.5 * gap, -2e-3, -2e-3}, hi{3e-3, 2e-3, 2e-3};
  const CellAverage c = average_cell(w, lo, hi);
  const double volume = (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  const double d = norm(w.particles.position[1] - w.particles.position[0]);
  const double arm_b = r - 0.5 * (2 * r - d);
  EXPECT_NEAR(c.couple_stress[0][2], -arm_b * m.z / volume, 1e-12 * std::abs(arm_b * m.z / volume));
  EXPECT_NEAR(c.couple_stress[2][2], 0.0, 1e-30);
}

// In plane motion (the 2D mode) the solid of a cell is the discs' area within it times
// its depth: a disc wholly inside gives π r²·depth, one cut in half by a cell side
// half of that, and the void ratio is the layer's cell area over the discs' area − 1.
TEST(CellAverage, InPlaneMotionTheSolidIsTheDiscsPrism) {
  World w;
  w.settings.planar = true;
  w.settings.threads = 1;
  w.add_material(table1(0.0, false));
  const double r = 1e-3, depth = 2e-3;
  w.add_sphere({3e-3, 3e-3, 0.5 * depth}, r);  // wholly inside the cell below
  w.add_sphere({6e-3, 3e-3, 0.5 * depth}, r);  // centre on the cell's side x = 6 mm
  w.prepare();
  const CellAverage c = average_cell(w, {0, 0, 0}, {6e-3, 6e-3, depth});
  const double discs = 1.5 * kPi * r * r;
  EXPECT_NEAR(c.solid_volume, discs * depth, 1e-12 * discs * depth);
  EXPECT_NEAR(c.void_ratio, 36e-6 / discs - 1.0, 1e-9);
  // The same spheres in 3D fill the cell by their volumes instead.
  w.settings.planar = false;
  const CellAverage spatial = average_cell(w, {0, 0, 0}, {6e-3, 6e-3, depth});
  const double spheres = 1.5 * 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_NEAR(spatial.solid_volume, spheres, 1e-10 * spheres);  // sphere_box_volume: ~1e-12 relative
}
