// Spheres reordered in memory (World::sort_spatially, reorder_spheres) keep every
// contact with its history: the reordered world moves as the original one, up to
// the rounding of sums taken in another order. Spheres grown in place
// (World::set_radii) take the mass and inertia of their new size and meet the
// neighbours their growth reaches.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "sandwall/particles/random_placement.hpp"
#include "sandwall/particles/spatial_order.hpp"
#include "sandwall/scenarios/sphere_order.hpp"
#include "sandwall/world/world.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kBox = 6e-3;  // m, cube side

// 420 grains (solid fraction 0.3) placed at random in a walled, z-periodic box, grown by 25 % into each
// other (solid fraction 0.59) so that they press and slide: frictional, rolling and periodic contacts,
// all with history.
World pressed_grains() {
  World w;
  w.settings.threads = 1;
  w.add_material(table1());
  Random random(5);
  std::vector<double> radius(420);
  for (double& r : radius) r = random.uniform(0.25e-3, 0.4e-3);
  const PlacementBox box{{0, 0, 0}, {kBox, kBox, kBox}, {false, false, true}, {}};
  const std::vector<Vec3> centre = place_randomly(radius, box, random, "test");
  for (std::size_t i = 0; i < radius.size(); ++i) w.add_sphere(centre[i], radius[i]);
  wall_in_cube(w, kBox);
  w.settings.skin = 0.05e-3;
  w.prepare();
  std::vector<double> grown = w.particles.radius;
  for (int k = 1; k <= 10; ++k) {
    for (std::size_t i = 0; i < grown.size(); ++i) grown[i] = radius[w.particles.id[i]] * (1.0 + 0.025 * k);
    w.set_radii(grown);
    w.run(50);
  }
  w.run(200);
  return w;
}

// Positions by sphere id.
std::vector<Vec3> positions_by_id(const World& w) {
  std::vector<Vec3> x(w.particles.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[w.particles.id[i]] = w.particles.position[i];
  return x;
}

}  // namespace

TEST(ReorderSpheres, ContactsAndHistoryFollowTheSpheres) {
  World a = pressed_grains();
  ASSERT_GT(a.contact_count(), 100u);
  std::size_t periodic = 0, sheared = 0;
  for (std::size_t p = 0; p < a.pairs.size(); ++p) {
    periodic += a.pairs.image[p] != kSameImage;
    sheared += a.pairs.touching[p] && norm(a.pairs.history.shear_force.get(p)) > 0.0;
  }
  ASSERT_GT(periodic, 0u) << "the test needs contacts across the periodic boundary";
  ASSERT_GT(sheared, 50u) << "the test needs tangential history";
  World b = a;
  // Reversed order: every pair turns round (first and second swap).
  std::vector<std::uint32_t> reversed(b.particles.size());
  std::iota(reversed.rbegin(), reversed.rend(), 0u);
  b.reorder_spheres(reversed);
  EXPECT_EQ(b.contact_count(), a.contact_count());

  a.run(300);
  b.run(300);
  const std::vector<Vec3> xa = positions_by_id(a), xb = positions_by_id(b);
  double largest = 0.0, moved = 0.0;
  const std::vector<Vec3> x0 = positions_by_id(pressed_grains());
  for (std::size_t i = 0; i < xa.size(); ++i) {
    largest = std::max(largest, norm(xa[i] - xb[i]));
    moved = std::max(moved, norm(xa[i] - x0[i]));
  }
  // The spheres move by micrometres in these 300 steps; sums in another order differ
  // in the last bits (1e-16 relative) and 300 steps of contact dynamics amplify that
  // by far less than 1e6. A history with a wrong sign or on the wrong pair moves a
  // sphere by its share of the motion instead, ~1e-7 m.
  EXPECT_GT(moved, 1e-7) << "the grains must move for the comparison to mean something";
  EXPECT_LT(largest, 1e-12) << "largest position difference, m";
}

TEST(ReorderSpheres, SortingAPreparedWorldKeepsItsContacts) {
  World a = pressed_grains();
  const std::size_t contacts = a.contact_count(), wall_contacts = a.wall_contacts.touching_count();
  a.sort_spatially();
  EXPECT_EQ(a.contact_count(), contacts);
  EXPECT_EQ(a.wall_contacts.touching_count(), wall_contacts);
  for (std::size_t p = 0; p < a.pairs.size(); ++p) EXPECT_LT(a.pairs.first[p], a.pairs.second[p]);
  a.run(10);
}

TEST(SetRadii, MassAndInertiaFollowTheRadius) {
  World w;
  w.add_material(table1());
  w.add_sphere({0, 0, 0}, 1e-3);
  w.set_radii({2e-3});
  EXPECT_DOUBLE_EQ(w.particles.radius[0], 2e-3);
  EXPECT_NEAR(1.0 / w.particles.inverse_mass[0], sphere_mass(2e-3), 1e-12 * sphere_mass(2e-3));
  EXPECT_NEAR(1.0 / w.particles.inverse_inertia[0], 0.4 * sphere_mass(2e-3) * 4e-6, 1e-12 * sphere_mass(2e-3) * 4e-6);
}

TEST(SetRadii, GrowthReachesNeighboursWithoutAnyMotion) {
  // Two spheres at rest, 10 skins apart: growth alone must bring them into contact
  // and the neighbour lists must see it, though neither sphere moved.
  World w;
  w.settings.threads = 1;
  w.add_material(table1());
  const double r = 1e-3, skin = 1e-5, gap = 10 * skin;
  w.settings.skin = skin;
  w.add_sphere({0, 0, 0}, r);
  w.add_sphere({2 * r + gap, 0, 0}, r);
  w.prepare();
  w.run(1);
  ASSERT_EQ(w.contact_count(), 0u);
  double grown = r;
  for (int k = 0; k < 48; ++k) {  // by skin/8 at a time: 6 skins each, 2 skins of overlap
    grown += skin / 8;
    w.set_radii({grown, grown});
    w.particles.velocity = {Vec3{}, Vec3{}};
    w.run(1);
  }
  EXPECT_EQ(w.contact_count(), 1u);
}

TEST(SphereOrder, SortsAgainOnlyWhenTheOrderHasDrifted) {
  World w = pressed_grains();
  SphereOrder order;
  order.sort(w);
  const double sorted = mean_index_distance(w.pairs.first, w.pairs.second, w.particles.size());
  EXPECT_DOUBLE_EQ(order.reference, sorted);
  // Still in order: no sort at a check.
  EXPECT_FALSE(order.keep(w, SphereOrder::kCheckSteps));
  // Shuffled (a specimen that has mixed completely): sorted again at the next check,
  // not between checks.
  std::vector<std::uint32_t> shuffled(w.particles.size());
  std::iota(shuffled.begin(), shuffled.end(), 0u);
  Random random(9);
  for (std::size_t i = shuffled.size() - 1; i > 0; --i)
    std::swap(shuffled[i], shuffled[static_cast<std::size_t>(random.uniform() * static_cast<double>(i + 1))]);
  w.reorder_spheres(shuffled);
  ASSERT_GT(mean_index_distance(w.pairs.first, w.pairs.second, w.particles.size()), SphereOrder::kDrift * sorted);
  EXPECT_FALSE(order.keep(w, SphereOrder::kCheckSteps + 1));
  EXPECT_TRUE(order.keep(w, 2 * SphereOrder::kCheckSteps));
  EXPECT_EQ(order.sorts, 1);
  EXPECT_LE(mean_index_distance(w.pairs.first, w.pairs.second, w.particles.size()), 1.0000001 * sorted);
}
