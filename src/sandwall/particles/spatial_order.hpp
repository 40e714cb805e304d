// Spatial ordering of spheres along a Morton (Z-order) curve. Spheres that are close
// in space become close in memory, so a contact's two spheres usually share cache
// lines, and a thread's contiguous block of spheres is also a compact region of space:
// the data one core writes in one stage is mostly read by the same core in the next.
#pragma once

#include <cstdint>
#include <vector>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

// How the curve cuts the box [lower, upper] into cells (at most 2^21 along an axis).
enum class MortonCells : std::uint8_t {
  // 2^21 along every axis: cells of the box's proportions, the order of the states of
  // versions before near_cubes (a file without the rule, world_state.cpp). In a box
  // 40 times longer than wide the cells are 40 times longer than wide too: grains
  // side by side across the width lie far apart in the order, and the curve's first
  // halving — a two-thread split of the spheres — cuts the box along its length.
  box_proportions = 0,
  // 2^(21 − m) along an axis 2^m times shorter than the longest (m rounded to the
  // nearest integer): cells as near to cubes as powers of two allow, so that the
  // curve's first halvings cut the longest axis. The order of box_proportions for a
  // box whose edges are all within a factor √2 of the longest.
  near_cubes = 1,
};

// Indices of `positions` in Morton order of their cells in the box [lower, upper];
// ties keep the input order, so the result is deterministic.
std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& positions, const Vec3& lower, const Vec3& upper,
                                        MortonCells cells);

// Mean |i − j| over the index pairs (i, j) = (first[p], second[p]), as a fraction of
// the sphere count n: how far apart in memory the spheres of a contact are. Small
// right after a spatial sort; it grows as the specimen flows and mixes.
double mean_index_distance(const std::vector<std::uint32_t>& first, const std::vector<std::uint32_t>& second,
                           std::size_t n);

}  // namespace sandwall
