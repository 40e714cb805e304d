// Removing spheres (grains that left the shear box): the others keep their order,
// their contacts and the contacts' history, and a removed sphere leaves no contact
// behind, neither with spheres nor with walls.
#include <gtest/gtest.h>

#include <cstring>

#include "sandwall/world/world.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

// Four spheres in a row along x, overlapping pairwise, resting on a floor; the row is
// pushed sideways so that every contact carries tangential history.
World sheared_row() {
  World w;
  w.settings.threads = 1;
  w.add_material(table1());
  const double r = 1e-3;
  for (int k = 0; k < 4; ++k) w.add_sphere({k * 1.9999 * r, r * 0.9999, 0.0}, r);
  w.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  w.prepare();
  for (std::size_t s = 0; s < 4; ++s) w.particles.velocity[s] = {0, 0, 1e-3 * static_cast<double>(s)};
  w.run(3);
  return w;
}

}  // namespace

TEST(RemoveSpheres, OthersKeepOrderContactsAndHistory) {
  World w = sheared_row();
  ASSERT_EQ(w.contact_count(), 3u);
  // The history of the pair (2, 3) before removing sphere 0.
  ContactHistory before{};
  for (std::size_t p = 0; p < w.pairs.size(); ++p)
    if (w.pairs.first[p] == 2 && w.pairs.second[p] == 3) before = w.pairs.history.get(p);
  ASSERT_GT(norm(before.shear_force), 0.0) << "the row must carry tangential history";
  const Vec3 x3 = w.particles.position[3];

  EXPECT_EQ(w.remove_spheres({1, 0, 0, 0}), 1u);
  ASSERT_EQ(w.particles.size(), 3u);
  EXPECT_EQ(w.particles.position[2], x3);  // the old sphere 3 is now sphere 2
  EXPECT_EQ(w.contact_count(), 2u);
  bool found = false;
  for (std::size_t p = 0; p < w.pairs.size(); ++p)
    if (w.pairs.first[p] == 1 && w.pairs.second[p] == 2) {
      found = true;
      const ContactHistory after = w.pairs.history.get(p);
      EXPECT_EQ(std::memcmp(&after, &before, sizeof before), 0) << "history carried bit for bit";
    }
  EXPECT_TRUE(found);
  // Every sphere still has exactly one floor contact.
  EXPECT_EQ(w.wall_contacts.touching_count(), 3u);
  for (std::uint32_t s : w.wall_contacts.sphere) EXPECT_LT(s, 3u);
  w.run(5);  // and the world steps on
  EXPECT_EQ(w.particles.size(), 3u);
}

TEST(RemoveSpheres, RemovingTheMiddleBreaksBothItsContacts) {
  World w = sheared_row();
  EXPECT_EQ(w.remove_spheres({0, 1, 0, 0}), 1u);
  EXPECT_EQ(w.contact_count(), 1u);  // only the old (2, 3), now (1, 2)
  EXPECT_EQ(w.remove_spheres({0, 0, 0}), 0u);
}
