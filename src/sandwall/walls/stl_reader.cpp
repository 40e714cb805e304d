#include "sandwall/walls/stl_reader.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "sandwall/core/error.hpp"

namespace sandwall {
namespace {

std::vector<std::array<Vec3, 3>> parse_binary(const std::string& bytes, const std::string& path) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::vector<std::array<Vec3, 3>> tris;
  tris.reserve(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* rec = bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 12;  // skip the stored normal
    std::array<Vec3, 3> tri{};
    for (std::size_t c = 0; c < 3; ++c) {
      float xyz[3];
      std::memcpy(xyz, rec + 12 * c, 12);
      tri[c] = {xyz[0], xyz[1], xyz[2]};
      if (!is_finite(tri[c]))
        throw InputError(path + ": triangle " + std::to_string(t + 1) + " has a coordinate that is not finite");
    }
    tris.push_back(tri);
  }
  return tris;
}

std::vector<std::array<Vec3, 3>> parse_ascii(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string line;
  long line_no = 0;
  std::vector<std::array<Vec3, 3>> tris;
  std::array<Vec3, 3> tri{};
  int corner = -1;  // -1: outside a facet's loop
  bool seen_solid = false;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;
    if (word == "solid") {
      seen_solid = true;
    } else if (word == "facet" || word == "endfacet" || word == "endsolid") {
      // the stored normal is recomputed from the vertex order
    } else if (word == "outer") {
      corner = 0;
    } else if (word == "vertex") {
      if (corner < 0 || corner > 2)
        throw input_error_at(path, line_no, "'vertex' outside a facet's 'outer loop', or more than three in one loop");
      Vec3 p;
      if (!(words >> p.x >> p.y >> p.z)) throw input_error_at(path, line_no, "expected three numbers after 'vertex'");
      if (!is_finite(p)) throw input_error_at(path, line_no, "vertex coordinate is not finite");
      tri[corner++] = p;
    } else if (word == "endloop") {
      if (corner != 3) throw input_error_at(path, line_no, "a facet loop needs exactly three vertices");
      tris.push_back(tri);
      corner = -1;
    } else {
      throw input_error_at(path, line_no, "unexpected '" + word + "' in an ASCII STL file");
    }
  }
  if (!seen_solid) throw InputError(path + ": not an STL file (no 'solid' header)");
  if (tris.empty()) throw InputError(path + ": the STL file holds no facets");
  return tris;
}

}  // namespace

TriMesh read_stl(const std::string& path, double scale) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open the STL file for reading");
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::vector<std::array<Vec3, 3>> tris;
  bool binary = false;
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary = bytes.size() == 84 + 50 * static_cast<std::size_t>(count);
  }
  if (binary) {
    tris = parse_binary(bytes, path);
  } else if (bytes.compare(0, 5, "solid") == 0 || bytes.find("solid") < 16) {
    tris = parse_ascii(bytes, path);
  } else {
    throw InputError(path + ": not an STL file (neither an ASCII 'solid' nor a binary file of consistent size)");
  }
  for (auto& tri : tris)
    for (Vec3& p : tri) p *= scale;
  return TriMesh::from_triangles(tris, path);
}

}  // namespace sandwall
