// Domain: the simulation box and which of its axes are periodic (docs/physics.md "Frame and units";
// the shear specimen is periodic in z). Along a periodic axis positions are wrapped
// into [lower, upper) whenever neighbours are rebuilt, and a pair's separation uses
// the image shift recorded with it; along a non-periodic axis the box is only a
// hint (spheres are kept in by walls).
#pragma once

#include <array>
#include <cstdint>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

// A periodic image: −1, 0 or +1 periods along each axis, coded in one byte as
// (i_x + 1) + 3·(i_y + 1) + 9·(i_z + 1). The pair table keeps this code for each
// pair instead of the shift vector (1 byte against 24).
inline constexpr std::uint8_t kSameImage = 13;
inline constexpr int kImageCount = 27;

constexpr std::uint8_t image_code(const std::array<int, 3>& periods) {
  return static_cast<std::uint8_t>((periods[0] + 1) + 3 * (periods[1] + 1) + 9 * (periods[2] + 1));
}
// The inverse of image_code for a shift whose components are 0 or ± one period.
inline std::uint8_t image_of_shift(const Vec3& shift) {
  std::array<int, 3> periods{};
  for (int k = 0; k < 3; ++k) periods[k] = (shift[k] > 0.0) - (shift[k] < 0.0);
  return image_code(periods);
}

struct Domain {
  Vec3 lower{};  // m
  Vec3 upper{};  // m
  std::array<bool, 3> periodic{false, false, false};

  Vec3 length() const { return upper - lower; }

  // The shift of image `code`: exactly ±(upper − lower) along its shifted axes, 0
  // along the others.
  Vec3 image_shift(std::uint8_t code) const {
    Vec3 shift;
    for (int k = 0; k < 3; ++k, code /= 3)
      if (code % 3 != 1) shift[k] = code % 3 == 0 ? -(upper[k] - lower[k]) : upper[k] - lower[k];
    return shift;
  }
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
