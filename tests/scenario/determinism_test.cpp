// Determinism (DESIGN.md): the same input gives the same bits for any thread count.
// A dense packing with walls, rolling resistance, damping, gravity and a mesh floor
// is advanced with 1 and with 2 threads and the state hashes must agree.
#include <gtest/gtest.h>

#include "sandwall/io/packing_file.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

std::uint64_t run_dense_packing(int threads, std::uint64_t steps) {
  const Packing packing = read_packing(std::string(SANDWALL_SOURCE_DIR) + "/bench/packing_5000.txt");
  World world;
  world.settings.threads = threads;
  world.settings.time_step = 2.3e-7;
  world.settings.gravity = {0, -9.81, 0};
  world.add_material(table1());
  for (std::size_t i = 0; i < packing.centres.size(); ++i) world.add_sphere(packing.centres[i], packing.radii[i]);
  const Vec3 hi = packing.box;
  // Saw-tooth floor as a mesh, the other faces planes; periodic along z.
  std::vector<std::array<Vec3, 3>> tris;
  const double pitch = hi.x / 10.0, depth = 0.2e-3;
  for (int k = 0; k < 10; ++k) {
    const Vec3 a{k * pitch, 0, -1e-3}, b{(k + 0.5) * pitch, -depth, -1e-3}, c{(k + 1) * pitch, 0, -1e-3};
    const Vec3 dz{0, 0, hi.z + 2e-3};
    tris.push_back({a, b + dz, b});
    tris.push_back({a, a + dz, b + dz});
    tris.push_back({b, c + dz, c});
    tris.push_back({b, b + dz, c + dz});
  }
  world.add_wall(make_mesh_wall("floor", TriMesh::from_triangles(tris, "saw-tooth")));
  world.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}));
  world.add_wall(make_plane_wall("x+", hi, {-1, 0, 0}));
  Wall top = make_plane_wall("y+", hi, {0, -1, 0});
  top.velocity = {0, -0.05, 0};  // a moving wall compresses the packing
  world.add_wall(top);
  world.domain = {{0, -1.0, 0}, {hi.x, 1.0, hi.z}, {false, false, true}};
  world.prepare();
  world.run(steps);
  EXPECT_GT(world.contact_count(), 4000u);  // dense: coordination above 1.6 after 400 steps
  EXPECT_GT(world.walls[0].contact_count, 0u) << "the mesh floor must take part";
  return world.state_hash();
}

}  // namespace

TEST(Determinism, SameHashWithOneAndTwoThreads) {
  const std::uint64_t one = run_dense_packing(1, 400);
  const std::uint64_t two = run_dense_packing(2, 400);
  EXPECT_EQ(one, two);
  // And the hash does depend on the state: a different run length changes it.
  EXPECT_NE(one, run_dense_packing(2, 399));
}
