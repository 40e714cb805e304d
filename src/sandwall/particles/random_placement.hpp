// Random placement of spheres without overlap (random sequential addition): one
// sphere after another is put at a uniformly random place in a box and kept at the
// first place where it touches neither a sphere placed before nor an obstacle. The
// spheres are placed largest first, which fills a box densest (the small ones fill
// what the large ones leave), and reach a solid fraction of about 0.3–0.35 with
// little effort; beyond that, tries grow fast towards the jamming limit (≈ 0.38 for
// equal spheres). The result has no order of any kind: no layers, no lattice — the
// start of a specimen grown to its density in place (docs/engine.md "Specimen
// preparation").
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "sandwall/core/random.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct PlacementBox {
  Vec3 lower;  // m
  Vec3 upper;  // m
  // Along a periodic axis a sphere may cross the box's faces (it is imaged); along
  // the others its centre stays a radius inside them — except along a flat axis
  // (lower = upper, not periodic), on which every centre lies: one layer of spheres.
  std::array<bool, 3> periodic{false, false, false};
  // m, the distance of a point from an obstacle inside the box (e.g. a groove
  // profile), negative inside it; empty: none. A sphere needs clearance ≥ its radius.
  std::function<double(const Vec3&)> clearance;
};

// Centres for spheres of `radius` (by index), drawn from `random`. An InputError
// naming `what` (e.g. the configuration key that set the box) when a sphere finds no
// place in `max_tries` tries.
std::vector<Vec3> place_randomly(const std::vector<double>& radius, const PlacementBox& box, Random& random,
                                 const std::string& what, std::size_t max_tries = 100'000);

}  // namespace sandwall
