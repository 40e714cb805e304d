// `sandwall analyze RUN_DIR`: the micro-scale analysis of a wall shear run (paper
// §6–9, docs/validation.md §4) from its snapshots, so it can be rerun without rerunning the
// simulation. For each snapshot (all of snapshots/index.json, or the labels given):
//   analysis/profile_<label>.csv  cells 5d50 (x) × 1d50 (y) × 5d50 (z, or the width
//       when narrower) at mid-length, moved by d50 up the height: h/d50, u_x, ω_z,
//       e, σ11, σ22, σ12, σ21, m13, m23, ω_z·d50/u_x;
//   analysis/map_<label>.csv      5d50 cubes moved by d50 over the x–y plane: x, y,
//       u_x, ω_z, e;
//   analysis/fabric_<label>.csv   mean normal contact force per 10° of orientation in
//       the x–y plane;
//   analysis/fabric_along_<label>.csv  the fabric's principal orientation, pair count
//       and mean normal force over each fifth of the length from the pushing wall;
//   analysis/wall_load_<label>.csv  the top wall's normal and shear stress and the
//       bottom wall's vertical and shear stress on 5d50 strips of the box's length,
//       from the pushing (left) wall (analysis/wall_load_profile.hpp);
//   analysis/<label>.json         shear zone thickness t_s (5 % rule), wall slip
//       fraction and A = ω·d50/u of the wall cell (the lowest profile cell above the
//       groove peaks), bottom-wall forces n′ (vertical, compression positive), t′
//       (along x) and moment m′ (the contact moments about z) over the mid 5d50 of
//       the length, t′·d50/m′, σ12·d50/m23 of the wall cell, the wall slip of the
//       grains touching the bottom wall over the middle three fifths of the length
//       (analysis/wall_contact_slip.hpp), their number and their A, the fabric's
//       principal orientation, the centre of the top and bottom walls' normal load from the
//       pushing wall as a fraction of the length (0.5: spread evenly) and the share
//       of it on the fifth of the length next to the pushing wall (0.2: evenly);
// and the keys shear_zone_thickness_d50, wall_slip_fraction, rotation_slip_ratio,
// wall_force_moment_ratio, contact_force_orientation_deg, top_load_centre_over_length
// (of the "end" snapshot, or the last one analysed) plus an "analysis" object per
// label are added to summary.json. ω_z is the rotation about +z (right-handed:
// anticlockwise in the x–y view; the paper's figures count clockwise as positive).
#pragma once

#include <string>
#include <vector>

namespace sandwall {

// Returns the labels analysed. An InputError when the run has no snapshots or a
// label is unknown.
std::vector<std::string> analyze_wall_shear(const std::string& run_dir, const std::vector<std::string>& labels);

}  // namespace sandwall
