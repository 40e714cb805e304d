// STL import (ASCII and binary), vertex welding, connectivity, and the closest-point
// regions the mesh contact rule is built on.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "sandwall/core/error.hpp"
#include "sandwall/walls/mesh_contact.hpp"
#include "sandwall/walls/stl_reader.hpp"
#include "test_support.hpp"

using namespace sandwall;
using sandwall::testing::temp_path;
using sandwall::testing::write_text;

namespace {

const char* kSquareAscii = R"(solid square
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 1 1 0
    endloop
  endfacet
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 1 0
      vertex 0 1 0
    endloop
  endfacet
endsolid square
)";

void write_binary_square(const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  char header[80] = "binary square";
  out.write(header, 80);
  const std::uint32_t count = 2;
  out.write(reinterpret_cast<const char*>(&count), 4);
  const float tris[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 1, 0}, {0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 1, 0}};
  for (const auto& t : tris) {
    out.write(reinterpret_cast<const char*>(t), 48);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

}  // namespace

TEST(Stl, AsciiSquareIsWeldedIntoFourVerticesAndFiveEdges) {
  const std::string path = temp_path("square.stl");
  write_text(path, kSquareAscii);
  const TriMesh m = read_stl(path);
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.edges.size(), 5u);
  // The diagonal is shared by both triangles; the four sides by one each.
  int shared = 0;
  for (std::size_t e = 0; e < m.edges.size(); ++e)
    shared += (m.edge_triangle_start[e + 1] - m.edge_triangle_start[e]) == 2;
  EXPECT_EQ(shared, 1);
  EXPECT_NEAR(m.face_normals[0].z, 1.0, 1e-15);
}

TEST(Stl, BinaryGivesTheSameMeshAsAscii) {
  const std::string path = temp_path("square_bin.stl");
  write_binary_square(path);
  const TriMesh m = read_stl(path, 1e-3);
  EXPECT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_NEAR(m.vertices[2].x, 1e-3, 1e-15);  // scaled from millimetres
}

TEST(Stl, NotAnStlFileIsRejectedNamingTheFile) {
  const std::string path = temp_path("not_an.stl");
  write_text(path, "hello, I am a text file\nwith two lines\n");
  try {
    read_stl(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not_an.stl"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not an STL"), std::string::npos) << e.what();
  }
}

TEST(Stl, BrokenAsciiNamesTheLine) {
  const std::string path = temp_path("broken.stl");
  write_text(path, "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 zero 0\n");
  try {
    read_stl(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.stl:5:"), std::string::npos) << e.what();
  }
}

TEST(Stl, DegenerateTriangleIsRejected) {
  const std::string path = temp_path("degenerate.stl");
  write_text(path,
             "solid d\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 2 0 0\nendloop\nendfacet\n"
             "endsolid d\n");
  EXPECT_THROW(read_stl(path), InputError);
}

TEST(ClosestPoint, ClassifiesFaceEdgeAndVertexRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  EXPECT_EQ(closest_point_on_triangle({0.2, 0.2, 1}, a, b, c).region, TriangleRegion::face);
  EXPECT_EQ(closest_point_on_triangle({0.5, -1, 1}, a, b, c).region, TriangleRegion::edge0);
  EXPECT_EQ(closest_point_on_triangle({1, 1, 1}, a, b, c).region, TriangleRegion::edge1);
  EXPECT_EQ(closest_point_on_triangle({-1, 0.5, 1}, a, b, c).region, TriangleRegion::edge2);
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 0}, a, b, c).region, TriangleRegion::vertex0);
  EXPECT_EQ(closest_point_on_triangle({2, -0.1, 0}, a, b, c).region, TriangleRegion::vertex1);
  EXPECT_EQ(closest_point_on_triangle({-0.1, 2, 0}, a, b, c).region, TriangleRegion::vertex2);
  const TrianglePoint q = closest_point_on_triangle({0.2, 0.3, 0.7}, a, b, c);
  EXPECT_NEAR(norm(q.point - Vec3{0.2, 0.3, 0}), 0.0, 1e-15);
}
