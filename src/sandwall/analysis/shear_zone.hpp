// Measures of the wall shear zone from a profile across the specimen height and from
// the contact network (docs/validation.md §4, paper §6–8).
//   shear zone thickness t_s: the extent of the contiguous run of profile cells
//     around the largest |ω| in which |ω| ≥ `fraction` (5 %) of that largest value,
//     from the lower edge of its lowest cell to the upper edge of its highest;
//   contact force fabric in the x–y plane: each touching sphere pair's normal
//     projected on x–y, its angle taken in [0°, 180°), binned; per bin the mean |F_n|
//     and the count; the principal orientation is the major eigenvector of
//     Σ |F_n|·n⊗n (x–y components), as an angle in [0°, 180°) from +x.
#pragma once

#include <limits>
#include <vector>

#include "sandwall/world/world.hpp"

namespace sandwall {

struct ProfilePoint {
  double height;    // m, cell centre
  double rotation;  // rad, ω of the cell (any sign)
};

// cell_height: m, the cells' extent along the height. 0 when no cell rotates.
double shear_zone_thickness(const std::vector<ProfilePoint>& profile, double cell_height, double fraction = 0.05);

struct ForceFabric {
  std::vector<double> bin_centre_deg;
  std::vector<double> mean_normal_force;  // N
  std::vector<int> count;
  double principal_orientation_deg = 0.0;
};

// Of the pairs whose centres' midpoint lies in x ∈ [x_lo, x_hi) — all by default; a
// range with no pair has empty bins and orientation 0.
ForceFabric contact_force_fabric(const World& world, int bins = 18,
                                 double x_lo = -std::numeric_limits<double>::infinity(),
                                 double x_hi = std::numeric_limits<double>::infinity());

}  // namespace sandwall
