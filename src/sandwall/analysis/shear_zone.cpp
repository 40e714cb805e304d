#include "sandwall/analysis/shear_zone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sandwall {

double shear_zone_thickness(const std::vector<ProfilePoint>& profile, double cell_height, double fraction) {
  std::size_t peak = 0;
  for (std::size_t k = 0; k < profile.size(); ++k)
    if (std::abs(profile[k].rotation) > std::abs(profile[peak].rotation)) peak = k;
  if (profile.empty() || profile[peak].rotation == 0.0) return 0.0;
  const double limit = fraction * std::abs(profile[peak].rotation);
  std::size_t lo = peak, hi = peak;
  while (lo > 0 && std::abs(profile[lo - 1].rotation) >= limit) --lo;
  while (hi + 1 < profile.size() && std::abs(profile[hi + 1].rotation) >= limit) ++hi;
  return profile[hi].height - profile[lo].height + cell_height;
}

ForceFabric contact_force_fabric(const World& world, int bins, double x_lo, double x_hi) {
  ForceFabric f;
  f.bin_centre_deg.resize(bins);
  f.mean_normal_force.assign(bins, 0.0);
  f.count.assign(bins, 0);
  const double width = 180.0 / bins;
  for (int b = 0; b < bins; ++b) f.bin_centre_deg[b] = (b + 0.5) * width;
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  const ParticleStore& p = world.particles;
  const PairTable& t = world.pairs;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!t.touching[k]) continue;
    const Vec3 d = p.position[t.second[k]] + t.shift(k) - p.position[t.first[k]];
    const double mid_x = p.position[t.first[k]].x + 0.5 * d.x;
    if (mid_x < x_lo || mid_x >= x_hi) continue;
    const Vec3 n = (1.0 / norm(d)) * d;
    const double fn = std::abs(dot(t.force_on_second[k], n));
    const double planar = std::hypot(n.x, n.y);
    if (planar == 0.0) continue;  // a normal along z has no x–y orientation
    double angle = std::atan2(n.y, n.x) * 180.0 / std::numbers::pi;
    if (angle < 0.0) angle += 180.0;
    if (angle >= 180.0) angle -= 180.0;
    const int b = std::min(bins - 1, static_cast<int>(angle / width));
    f.mean_normal_force[b] += fn;
    ++f.count[b];
    const double cx = n.x / planar, cy = n.y / planar;
    sxx += fn * cx * cx;
    sxy += fn * cx * cy;
    syy += fn * cy * cy;
  }
  for (int b = 0; b < bins; ++b)
    if (f.count[b] > 0) f.mean_normal_force[b] /= f.count[b];
  // Major eigenvector of the symmetric 2×2 tensor: angle ½·atan2(2s_xy, s_xx − s_yy).
  double theta = 0.5 * std::atan2(2.0 * sxy, sxx - syy) * 180.0 / std::numbers::pi;
  if (theta < 0.0) theta += 180.0;
  f.principal_orientation_deg = theta;
  return f;
}

}  // namespace sandwall
