// The sphere–mesh rule (docs/physics.md): on a flat region tiled by many triangles a
// sphere feels exactly the force of one plane — over a face, a shared edge or a
// shared vertex, and while sliding across them; in a V-groove it gets two contacts,
// on a ridge one.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

constexpr double kR = 0.5e-3;

// 8 × 8 squares of 1 mm in the plane y = 0, each cut along the same diagonal, so
// that inner vertices are shared by six triangles.
TriMesh flat_tiling() {
  std::vector<std::array<Vec3, 3>> tris;
  const double s = 1e-3;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const Vec3 a{i * s, 0, j * s}, b{(i + 1) * s, 0, j * s}, c{(i + 1) * s, 0, (j + 1) * s}, d{i * s, 0, (j + 1) * s};
      tris.push_back({a, c, b});  // normals +y
      tris.push_back({a, d, c});
    }
  return TriMesh::from_triangles(tris, "flat tiling");
}

struct Pair {
  World mesh_world, plane_world;
  Vec3 start, velocity, spin;
  Pair(const Vec3& start_, const Vec3& velocity_, const Vec3& spin_) : start(start_), velocity(velocity_), spin(spin_) {
    for (World* w : {&mesh_world, &plane_world}) {
      w->settings.local_damping = 0.0;
      w->settings.threads = 1;
      w->settings.time_step = 2e-7;
      w->add_material(table1());
      w->add_sphere(start, kR);
    }
    mesh_world.add_wall(make_mesh_wall("tiles", flat_tiling()));
    plane_world.add_wall(make_plane_wall("plane", {0, 0, 0}, {0, 1, 0}));
    mesh_world.prepare();
    plane_world.prepare();
  }
  // Steps both worlds with the sphere's motion prescribed (the same in both, so that any
  // difference comes from the wall alone) and returns the largest
  // relative difference of the wall forces.
  double step_and_compare(int steps) {
    double worst = 0.0;
    for (int k = 0; k < steps; ++k) {
      for (World* w : {&mesh_world, &plane_world}) {
        w->particles.position[0] = start + (k * w->time_step()) * velocity;
        w->particles.velocity[0] = velocity;
        w->particles.angular_velocity[0] = spin;
      }
      mesh_world.step();
      plane_world.step();
      EXPECT_EQ(mesh_world.walls[0].contact_count, 1u) << "step " << k;
      const Vec3 fm = mesh_world.walls[0].force, fp = plane_world.walls[0].force;
      worst = std::max(worst, norm(fm - fp) / norm(fp));
    }
    return worst;
  }
};

}  // namespace

// The overlap is 1 µm of a 0.5 mm radius: the mesh and the plane compute it from
// coordinates that differ in round-off, which is amplified by R/U = 500 in the
// force; 1e-9 is far above that and far below any real difference (a second contact
// would double the force).
constexpr double kTolerance = 1e-9;
const double kStartY = kR - 1e-6;

TEST(MeshWall, FaceInteriorFeelsOnePlane) {
  Pair p({2.3e-3, kStartY, 2.7e-3}, {0, 0, 0}, {0, 0, 0});
  EXPECT_LT(p.step_and_compare(200), kTolerance);
}

TEST(MeshWall, SharedEdgeFeelsOnePlane) {
  Pair side({3.0e-3, kStartY, 2.4e-3}, {}, {});
  EXPECT_LT(side.step_and_compare(200), kTolerance);
  Pair diagonal({3.4e-3, kStartY, 2.4e-3}, {}, {});
  EXPECT_LT(diagonal.step_and_compare(200), kTolerance);
}

TEST(MeshWall, SharedVertexFeelsOnePlane) {
  Pair p({3.0e-3, kStartY, 2.0e-3}, {}, {});
  EXPECT_LT(p.step_and_compare(200), kTolerance);
}

TEST(MeshWall, SlidingAcrossManyTrianglesFeelsOnePlane) {
  // Sliding and spinning so that shear force and rolling moment are both loaded and
  // must be carried from triangle to triangle; crosses edges and vertices.
  Pair p({1.1e-3, kStartY, 1.05e-3}, {1.0, 0, 1.0}, {3.0, 1.0, -2.0});
  EXPECT_LT(p.step_and_compare(20000), kTolerance);
  EXPECT_GT(p.mesh_world.particles.position[0].x, 4e-3) << "the sphere should cross several tiles";
  EXPECT_GT(norm(tangential_part(p.mesh_world.walls[0].force, {0, 1, 0})), 0.0);
}

namespace {

// The wall after one step of a sphere of radius kR held at `centre` above the mesh.
Wall one_step_on(const std::vector<std::array<Vec3, 3>>& tris, const Vec3& centre) {
  World world;
  world.settings.local_damping = 0.0;
  world.settings.time_step = 1e-7;
  world.settings.threads = 1;
  world.add_material(table1());
  world.add_wall(make_mesh_wall("mesh", TriMesh::from_triangles(tris, "mesh")));
  world.add_sphere(centre, kR);
  world.prepare();
  world.step();
  return world.walls[0];
}

}  // namespace

TEST(MeshWall, VGrooveGivesTwoContactsAndAVerticalResultant) {
  // Valley along z at x = 0: faces y = −x (x < 0) and y = x (x > 0).
  const double L = 2e-3, zl = 2e-3;
  std::vector<std::array<Vec3, 3>> tris{{Vec3{-L, L, 0}, Vec3{0, 0, zl}, Vec3{0, 0, 0}},
                                        {Vec3{-L, L, 0}, Vec3{-L, L, zl}, Vec3{0, 0, zl}},
                                        {Vec3{0, 0, 0}, Vec3{L, L, zl}, Vec3{L, L, 0}},
                                        {Vec3{0, 0, 0}, Vec3{0, 0, zl}, Vec3{L, L, zl}}};
  const double overlap = 1e-6;
  const Wall wall = one_step_on(tris, {0, std::sqrt(2.0) * (kR - overlap), 1e-3});
  EXPECT_EQ(wall.contact_count, 2u);
  const Vec3 f = wall.force;
  const double expected = std::sqrt(2.0) * wall_stiffness(kR) * overlap;  // two normals at ±45°
  EXPECT_NEAR(f.y, -expected, 1e-6 * expected);
  EXPECT_NEAR(f.x, 0.0, 1e-9 * expected);
}

TEST(MeshWall, RidgeGivesOneContact) {
  // Ridge along z at x = 0, y = 0: faces y = x (x < 0) and y = −x (x > 0).
  const double L = 2e-3, zl = 2e-3;
  std::vector<std::array<Vec3, 3>> tris{{Vec3{-L, -L, 0}, Vec3{0, 0, 0}, Vec3{0, 0, zl}},
                                        {Vec3{-L, -L, 0}, Vec3{0, 0, zl}, Vec3{-L, -L, zl}},
                                        {Vec3{0, 0, 0}, Vec3{L, -L, 0}, Vec3{L, -L, zl}},
                                        {Vec3{0, 0, 0}, Vec3{L, -L, zl}, Vec3{0, 0, zl}}};
  const double overlap = 1e-6;
  const Wall wall = one_step_on(tris, {0, kR - overlap, 1e-3});
  EXPECT_EQ(wall.contact_count, 1u);
  EXPECT_NEAR(wall.force.y, -wall_stiffness(kR) * overlap, 1e-6 * wall_stiffness(kR) * overlap);
}
