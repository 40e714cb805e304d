// Vec3Columns: a sequence of 3-vectors stored as three columns (x, y, z).
// The layout of the contact history: the lane kernels load and store kLanes
// consecutive rows of one component with one instruction (core/lanes.hpp). Rows are
// read and written whole through get/set; there is no reference to a row, so an
// assignment cannot silently land in a temporary.
#pragma once

#include <cstddef>
#include <vector>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct Vec3Columns {
  std::vector<double> x, y, z;

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
  Vec3 get(std::size_t i) const { return {x[i], y[i], z[i]}; }
  void set(std::size_t i, const Vec3& v) {
    x[i] = v.x;
    y[i] = v.y;
    z[i] = v.z;
  }
  void resize(std::size_t n) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
  }
};

}  // namespace sandwall
