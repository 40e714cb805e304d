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

// Identical states give identical files: nothing of memory's leftovers (struct
// padding) is written.
TEST(WorldState, IdenticalStatesWriteIdenticalFiles) {
  World a = build(), b = build();
  a.run(50);
  b.run(50);
  a.save_state(temp_path("same_a.state"), "note");
  b.save_state(temp_path("same_b.state"), "note");
  const std::string bytes = read_all(temp_path("same_a.state"));
  EXPECT_EQ(bytes, read_all(temp_path("same_b.state")));
  World c = build();
  EXPECT_EQ(c.load_state(temp_path("same_a.state")), "note");
}

namespace {

// The InputError message of loading `bytes` as a state into a fresh build().
std::string load_error(const std::string& bytes) {
  const std::string path = temp_path("damaged.state");
  std::ofstream(path, std::ios::binary) << bytes;
  World w = build();
  try {
    w.load_state(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// A damaged state file is refused, not resumed with other numbers.
TEST(WorldState, AFlippedBitOrACutFileIsRefused) {
  World a = build();
  a.run(20);
  const std::string path = temp_path("flip.state");
  a.save_state(path);
  std::string bytes = read_all(path);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;  // in the positions, velocities or contact history
  EXPECT_NE(load_error(flipped).find("damaged (checksum mismatch)"), std::string::npos) << load_error(flipped);
  EXPECT_NE(load_error(bytes.substr(0, bytes.size() - 3)).find("truncated"), std::string::npos);
  EXPECT_EQ(load_error(bytes), "");
}

// A declared array size is checked against what the file holds before anything is
// allocated (2^26 positions in a file of a few hundred kB allocated 1.6 GB first).
TEST(WorldState, AnAbsurdArraySizeIsRefusedBeforeAllocating) {
  World a = build();
  const std::string path = temp_path("absurd.state");
  a.save_state(path);
  std::string bytes = read_all(path);
  const std::uint64_t spheres = a.particles.size(), absurd = 1ull << 26;
  const auto at = bytes.find(std::string(reinterpret_cast<const char*>(&spheres), sizeof spheres));
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, sizeof absurd, std::string(reinterpret_cast<const char*>(&absurd), sizeof absurd));
  const std::string error = load_error(bytes);
  EXPECT_NE(error.find("an array of 67108864 entries in a file of"), std::string::npos) << error;
}
