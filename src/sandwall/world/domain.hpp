// Domain: the simulation box and which of its axes are periodic (PHYSICS.md frame;
// the shear specimen is periodic in z). Along a periodic axis positions are wrapped
// into [lower, upper) whenever neighbours are rebuilt, and a pair's separation uses
// the image shift recorded with it; along a non-periodic axis the box is only a
// hint (spheres are kept in by walls).
#pragma once

#include <array>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct Domain {
  Vec3 lower{};  // m
  Vec3 upper{};  // m
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return upper - lower; }
  bool any_periodic() const { return periodic[0] || periodic[1] || periodic[2]; }

  // The position brought into [lower, upper) along periodic axes.
  Vec3 wrapped(Vec3 p) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double len = upper[k] - lower[k];
      p[k] -= len * std::floor((p[k] - lower[k]) / len);
      if (p[k] >= upper[k]) p[k] -= len;  // floor rounding at the upper edge
    }
    return p;
  }

  // Separation b − a by the nearest periodic image.
  Vec3 nearest_image(const Vec3& a, const Vec3& b) const {
    Vec3 d = b - a;
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double len = upper[k] - lower[k];
      d[k] -= len * std::round(d[k] / len);
    }
    return d;
  }
};

}  // namespace sandwall
