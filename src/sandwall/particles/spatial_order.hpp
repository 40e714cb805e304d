// Spatial ordering of spheres along a Morton (Z-order) curve. Spheres that are close
// in space become close in memory, so a contact's two spheres usually share cache
// lines, and a thread's contiguous block of spheres is also a compact region of space:
// the data one core writes in one stage is mostly read by the same core in the next.
#pragma once

#include <cstdint>
#include <vector>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

// Indices of `positions` in Morton order of their cells in the box [lower, upper]
// (21 bits per axis); ties keep the input order, so the result is deterministic.
std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& positions, const Vec3& lower, const Vec3& upper);

}  // namespace sandwall
