// STL import for mesh walls: ASCII and binary, detected from the content (a binary
// file whose 80-byte header happens to start with "solid" is still recognised by
// its exact size). Units: the coordinates are multiplied by `scale` (e.g. 1e-3 for
// a file drawn in millimetres). Errors name the file and, for ASCII, the line.
#pragma once

#include <string>

#include "sandwall/walls/tri_mesh.hpp"

namespace sandwall {

TriMesh read_stl(const std::string& path, double scale = 1.0);

}  // namespace sandwall
