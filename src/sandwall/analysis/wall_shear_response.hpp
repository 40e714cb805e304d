// Derived quantities of a wall shear curve (docs/validation.md §3), from the recorded
// series of shear displacement u_x, mobilized wall friction φw = atan(T/N) and
// volumetric strain εv (dilation positive):
//   φw,max and the u_x at which it occurs, from φw averaged over a window of u_x
//     centred on each record (`peak_window`; 0: the raw records) — a reduced box
//     sheds load in bursts, and the raw maximum would pick a burst, not the peak;
//     the raw maximum is reported beside it;
//   φw,res, the mean of φw over u_x ≥ residual_from, with its range (min, max);
//   εv at the last record.
#pragma once

#include <vector>

namespace sandwall {

struct WallShearPoint {
  double displacement;       // m, u_x
  double wall_friction;      // rad, φw
  double volumetric_strain;  // -, εv, dilation positive
};

struct WallShearResponse {
  double peak_friction = 0.0;                     // rad, φw,max (window-averaged)
  double displacement_at_peak = 0.0;              // m
  double raw_peak_friction = 0.0;                 // rad, the largest single record
  double peak_window = 0.0;                       // m
  double residual_friction = 0.0;                 // rad, φw,res
  double residual_min = 0.0, residual_max = 0.0;  // rad, range of φw over the residual window
  int residual_points = 0;
  double residual_from = 0.0;            // m
  double final_volumetric_strain = 0.0;  // -
};

// An InputError when the series is empty or no record reaches residual_from.
WallShearResponse analyse_wall_shear(const std::vector<WallShearPoint>& series, double residual_from,
                                     double peak_window = 0.0);

}  // namespace sandwall
