#include "sandwall/analysis/wall_shear_response.hpp"

#include <algorithm>
#include <string>

#include "sandwall/core/error.hpp"

namespace sandwall {

WallShearResponse analyse_wall_shear(const std::vector<WallShearPoint>& series, double residual_from,
                                     double peak_window) {
  if (series.empty()) throw InputError("wall shear analysis: the series is empty");
  WallShearResponse r;
  r.residual_from = residual_from;
  r.peak_window = peak_window;
  r.peak_friction = -1e300;
  r.raw_peak_friction = -1e300;
  // Window means, summed afresh for each record (no running sum to drift); the
  // half-width gets a relative 1e-9 so that records on its edge count on both sides.
  const double half = 0.5 * peak_window * (1.0 + 1e-9);
  std::size_t lo = 0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double u = series[k].displacement;
    while (series[lo].displacement < u - half) ++lo;
    double window_sum = 0.0;
    std::size_t n = 0;
    for (std::size_t j = lo; j < series.size() && series[j].displacement <= u + half; ++j, ++n)
      window_sum += series[j].wall_friction;
    const double mean = window_sum / static_cast<double>(n);
    if (mean > r.peak_friction) {
      r.peak_friction = mean;
      r.displacement_at_peak = u;
    }
    r.raw_peak_friction = std::max(r.raw_peak_friction, series[k].wall_friction);
  }
  double sum = 0.0;
  for (const WallShearPoint& p : series) {
    if (p.displacement >= residual_from) {
      if (r.residual_points == 0) r.residual_min = r.residual_max = p.wall_friction;
      r.residual_min = std::min(r.residual_min, p.wall_friction);
      r.residual_max = std::max(r.residual_max, p.wall_friction);
      sum += p.wall_friction;
      ++r.residual_points;
    }
  }
  if (r.residual_points == 0)
    throw InputError("wall shear analysis: no record at u_x ≥ " + std::to_string(residual_from) +
                     " m (shear.residual_from lies beyond the recorded displacement)");
  r.residual_friction = sum / r.residual_points;
  r.final_volumetric_strain = series.back().volumetric_strain;
  return r;
}

}  // namespace sandwall
