// A World saved to a state file and loaded into a freshly built one continues bit for
// bit as the saved one does.
#include <gtest/gtest.h>

#include "sandwall/core/error.hpp"
#include "sandwall/io/packing_file.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

World build() {
  const Packing packing = read_packing(std::string(SANDWALL_SOURCE_DIR) + "/bench/packing_5000.txt");
  World world;
  world.settings.threads = 2;
  world.settings.gravity = {0, -9.81, 0};
  world.add_material(table1());
  for (std::size_t i = 0; i < 2000; ++i) world.add_sphere(packing.centres[i], packing.radii[i]);
  const Vec3 hi = packing.box;
  world.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  world.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}));
  world.add_wall(make_plane_wall("x+", hi, {-1, 0, 0}));
  Wall top = make_plane_wall("top", hi, {0, -1, 0});
  top.velocity = {0, -0.2, 0};
  world.add_wall(top);
  world.domain = {{0, 0, 0}, hi, {false, false, true}};
  world.sort_spatially();
  return world;
}

}  // namespace

TEST(WorldState, SaveAndLoadContinuesBitForBit) {
  World a = build();
  a.run(300);
  const std::string path = temp_path("world.state");
  a.save_state(path);
  a.run(700);
  World b = build();
  b.load_state(path);
  EXPECT_EQ(b.step_count(), 300u);
  b.run(700);
  EXPECT_EQ(a.state_hash(), b.state_hash());
  EXPECT_EQ(a.rebuild_count(), b.rebuild_count());
}

TEST(WorldState, WrongFileIsAClearError) {
  const std::string path = temp_path("not_a_state");
  write_text(path, "hello");
  World w = build();
  EXPECT_THROW(w.load_state(path), InputError);
  EXPECT_THROW(w.load_state("/nonexistent/state"), InputError);
}
