// A World saved to a state file and loaded into a freshly built one continues bit for
// bit as the saved one does.
#include <gtest/gtest.h>

#include <cstring>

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

// Saved while the grains grow (set_radii every 10 steps, as a specimen's preparation
// grows them), between two neighbour rebuilds: the growth since the last rebuild is part
// of the state, or the resumed run rebuilds on another step than the saved one would
// (a resumed preparation of the quick triaxial cube diverged so, stopped at step 1,300).
TEST(WorldState, SavedWhileGrainsGrowContinuesBitForBit) {
  const auto grow = [](World& w, std::uint64_t steps) {
    for (std::uint64_t k = 0; k < steps; ++k) {
      if (w.step_count() % 10 == 0) {
        std::vector<double> r = w.particles.radius;
        for (double& x : r) x *= 1.0015;
        w.set_radii(r);
      }
      w.step();
    }
  };
  // Grains a little apart and at rest, no gravity, the walls still: only the growth
  // moves the neighbour lists, as in the first steps of a preparation.
  const auto loose = [] {
    World w = build();
    w.settings.gravity = {};
    for (Wall& wall : w.walls) wall.velocity = {};
    std::vector<double> r = w.particles.radius;
    for (double& x : r) x *= 0.97;
    w.set_radii(r);
    return w;
  };
  World a = loose();
  a.prepare();
  grow(a, 300);
  // Saved where the radii have grown since the last rebuild: right after a growth
  // step that did not rebuild (here the growth and the drift rebuild every 10–13 steps).
  std::uint64_t rebuilds_at_save = 0;
  for (int tries = 0; tries < 200; ++tries) {
    rebuilds_at_save = a.rebuild_count();
    const bool grew = a.step_count() % 10 == 0;
    grow(a, 1);
    if (grew && a.rebuild_count() == rebuilds_at_save) break;
  }
  ASSERT_EQ(a.step_count() % 10, 1u) << "no growth step without a rebuild";
  const std::string path = temp_path("growing.state");
  a.save_state(path);
  grow(a, 400);
  EXPECT_GE(a.rebuild_count(), rebuilds_at_save + 2) << "too few rebuilds after the save to test their schedule";
  World b = loose();
  b.load_state(path);
  grow(b, 400);
  EXPECT_EQ(a.rebuild_count(), b.rebuild_count());
  EXPECT_EQ(a.state_hash(), b.state_hash());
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

// The format version a state file says it is (the four bytes after the magic).
std::uint32_t file_version(const std::string& path) {
  const std::string bytes = read_all(path);
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + 16, sizeof v);
  return v;
}

}  // namespace

// A state keeps the cells of its spheres' Morton order (world_state.cpp, version 6): a
// World sorting in the cells of the box's proportions — every run of a version before
// the near-cube cells — writes the version 4 file it wrote then, and a World loading it
// sorts as that run did; one sorting in near cubes writes version 6 and loads them.
// The spheres lie in a box 8 × 2 × 1 (the first 2,000 of the packing squeezed), so that
// the two orders differ.
TEST(WorldState, AStateKeepsTheCellsOfItsSpheresOrder) {
  const auto elongated = [](MortonCells cells) {
    World w = build();
    for (Vec3& x : w.particles.position) x = {8.0 * x.x, 2.0 * x.y, x.z};
    w.settings.morton_cells = cells;
    return w;
  };
  const auto order_ids = [](World w) {
    w.sort_spatially();
    return w.particles.id;
  };
  EXPECT_NE(order_ids(elongated(MortonCells::box_proportions)), order_ids(elongated(MortonCells::near_cubes)));
  for (const MortonCells cells : {MortonCells::box_proportions, MortonCells::near_cubes}) {
    const World saved = elongated(cells);
    const std::string path = temp_path("cells.state");
    saved.save_state(path);
    EXPECT_EQ(file_version(path), cells == MortonCells::box_proportions ? 4u : 6u);
    World loaded = build();
    EXPECT_EQ(loaded.settings.morton_cells, MortonCells::near_cubes);  // a World built now
    loaded.load_state(path);
    EXPECT_EQ(loaded.settings.morton_cells, cells);
    EXPECT_EQ(order_ids(loaded), order_ids(saved));
  }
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

namespace {

// The World that wrote tests/data/world_state_v2.bin (format version 2, before the
// rolling lever moved from the World's settings into the material): the 130 spheres
// of packing_5000.txt inside a 3 mm cube, gravity, five fixed walls and a top wall
// moving down at 0.5 m/s, the lever min(R_A, R_B); saved after 300 steps.
World version2_world(RollingLimitRadius lever) {
  const double side = 3.0e-3;
  World w;
  w.settings.threads = 1;
  w.settings.gravity = {0, -9.81, 0};
  Material sand = table1();
  sand.rolling_limit_radius = lever;
  w.add_material(sand);
  w.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  w.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}));
  w.add_wall(make_plane_wall("x+", {side, side, side}, {-1, 0, 0}));
  w.add_wall(make_plane_wall("z-", {0, 0, 0}, {0, 0, 1}));
  w.add_wall(make_plane_wall("z+", {side, side, side}, {0, 0, -1}));
  Wall top = make_plane_wall("top", {side, side, side}, {0, -1, 0});
  top.velocity = {0, -0.5, 0};
  w.add_wall(top);
  return w;
}

}  // namespace

// A version 2 file written by the build before the lever moved continues with the
// lever this World's material was configured with, and gives the bits that build
// gave: 200 more steps ended at state hash 1899180d9ac0893f there. Loaded with the
// other lever it continues otherwise (the lever acts within these 200 steps, so the
// check can fail). Its materials save again as version 3 with the lever.
TEST(WorldState, AVersion2FileLoadsWithTheConfiguredLever) {
  const std::string fixture = std::string(SANDWALL_SOURCE_DIR) + "/tests/data/world_state_v2.bin";
  World w = version2_world(RollingLimitRadius::min);
  EXPECT_EQ(w.load_state(fixture), "version 2 fixture");
  EXPECT_EQ(w.step_count(), 300u);
  EXPECT_EQ(w.materials[0].rolling_limit_radius, RollingLimitRadius::min);
  w.run(200);
  EXPECT_EQ(w.state_hash(), 0x1899180d9ac0893full);

  World mean = version2_world(RollingLimitRadius::mean);
  mean.load_state(fixture);
  mean.run(200);
  EXPECT_NE(mean.state_hash(), 0x1899180d9ac0893full);

  const std::string resaved = temp_path("resaved_v3.state");
  w.save_state(resaved);
  World fresh = version2_world(RollingLimitRadius::mean);
  fresh.load_state(resaved);  // version 3: the file's lever, not the configured one
  EXPECT_EQ(fresh.materials[0].rolling_limit_radius, RollingLimitRadius::min);
}
