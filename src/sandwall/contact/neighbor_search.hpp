// Broad phase: which sphere pairs are close enough to touch before the next rebuild.
// A pair (i, j) is listed when |x_j + shift − x_i| < R_i + R_j + skin, with
// i < j, sorted by (i, j); `shift` is the offset of x_j's periodic image (coded as
// in domain.hpp: Domain::image_shift(image)). Two
// implementations share the contract: the cell grid used by the engine, and an O(N²)
// reference that the tests compare it against (after Jolt's broad phase).
#pragma once

#include <cstdint>
#include <vector>

#include "sandwall/core/domain.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct NeighborPair {
  std::uint32_t first = 0;
  std::uint32_t second = 0;
  std::uint8_t image = kSameImage;  // periodic image of `second` (domain.hpp)
};

// Cell grid with cells no smaller than 2·R_max + skin; a periodic axis needs at least
// three cells (InputError otherwise), which also guarantees a unique nearest image.
std::vector<NeighborPair> find_neighbors_grid(const std::vector<Vec3>& position, const std::vector<double>& radius,
                                              double skin, const Domain& domain);

// Every pair tested against every image: the reference, O(N²).
std::vector<NeighborPair> find_neighbors_brute_force(const std::vector<Vec3>& position,
                                                     const std::vector<double>& radius, double skin,
                                                     const Domain& domain);

}  // namespace sandwall
