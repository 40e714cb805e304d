#include "sandwall/analysis/wall_shear_response.hpp"

#include <algorithm>
#include <string>

#include "sandwall/core/error.hpp"

namespace sandwall {

WallShearResponse analyse_wall_shear(const std::vector<WallShearPoint>& series, double residual_from) {
  if (series.empty()) throw InputError("wall shear analysis: the series is empty");
  WallShearResponse r;
  r.residual_from = residual_from;
  r.peak_friction = series.front().wall_friction;
  r.displacement_at_peak = series.front().displacement;
  double sum = 0.0;
  for (const WallShearPoint& p : series) {
    if (p.wall_friction > r.peak_friction) {
      r.peak_friction = p.wall_friction;
      r.displacement_at_peak = p.displacement;
    }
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
