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

// Mean |i − j| over the index pairs (i, j) = (first[p], second[p]), as a fraction of
// the sphere count n: how far apart in memory the spheres of a contact are. Small
// right after a spatial sort; it grows as the specimen flows and mixes.
double mean_index_distance(const std::vector<std::uint32_t>& first, const std::vector<std::uint32_t>& second,
                           std::size_t n);

}  // namespace sandwall
