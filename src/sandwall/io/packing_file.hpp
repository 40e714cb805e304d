// Packing files: the plain text exchange format shared with the reference codes
// (`# box Lx Ly Lz` on the first line, then one `x y z r` line per sphere, SI units,
// '#' lines are comments). Reading validates every line and reports errors as
// "<file>:<line>: what is wrong".
#pragma once

#include <string>
#include <vector>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct Packing {
  Vec3 box;                   // m, box lengths from the header (lower corner at the origin)
  std::vector<Vec3> centres;  // m
  std::vector<double> radii;  // m
};

Packing read_packing(const std::string& path);
void write_packing(const std::string& path, const Packing& packing);

}  // namespace sandwall
