#include "sandwall/analysis/wall_load_profile.hpp"

#include <algorithm>
#include <cmath>

#include "sandwall/core/error.hpp"

namespace sandwall {

WallLoadProfile wall_load_profile(std::span<const WallForce> forces, const WallStrips& s) {
  if (!(s.length > 0.0) || !(s.strip > 0.0) || !(s.depth > 0.0))
    throw InputError("wall load profile: length, strip and depth must be positive");
  // A length of a whole number of strips, up to rounding, is that many strips.
  const auto count = static_cast<std::size_t>(std::ceil(s.length / s.strip - 1e-9));
  WallLoadProfile p;
  p.strip_centre.resize(count);
  std::vector<double> normal(count, 0.0), shear(count, 0.0), area(count, 0.0);
  for (std::size_t k = 0; k < count; ++k) {
    const double lo = static_cast<double>(k) * s.strip, hi = std::min(s.length, lo + s.strip);
    p.strip_centre[k] = 0.5 * (lo + hi);
    area[k] = (hi - lo) * s.depth;
  }
  double moment = 0.0, near = 0.0;
  for (const WallForce& f : forces) {
    const double along = f.x - s.x0;
    const auto k = static_cast<std::size_t>(std::clamp(std::floor(along / s.strip), 0.0, double(count - 1)));
    const double fn = dot(f.force, s.normal);
    normal[k] += fn;
    shear[k] += f.force.x;
    p.normal_force += fn;
    moment += fn * along;
    if (along < s.near) near += fn;
  }
  p.normal_stress.resize(count);
  p.shear_stress.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    p.normal_stress[k] = normal[k] / area[k];
    p.shear_stress[k] = shear[k] / area[k];
  }
  if (p.normal_force != 0.0) {
    p.load_centre = moment / p.normal_force;
    p.near_share = near / p.normal_force;
  }
  return p;
}

}  // namespace sandwall
