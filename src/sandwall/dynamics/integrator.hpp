// Leapfrog integration with Cundall's local non-viscous damping (paper eq. 7,
// docs/physics.md "Damping" and "Time integration"). Velocities live at half steps.
#pragma once

#include <vector>

#include "sandwall/particles/particle_store.hpp"

namespace sandwall {

struct IntegrationResult {
  double max_drift2 = 0.0;                                    // m², largest squared move since `reference` positions
  std::size_t first_invalid = static_cast<std::size_t>(-1);   // a sphere whose state is not finite
  std::size_t first_too_fast = static_cast<std::size_t>(-1);  // a sphere that moved > half its radius in one step
};

// Advances spheres [begin, end) by dt: per component k,
//   F_k ← F_k − α_d·sgn(v_k)·|F_k| with v_k the mid-step estimate v + ½·dt·F_k/m,
//   v ← v + dt·F/m, x ← x + dt·v, and the same for ω, T and I; θ ← θ + dt·ω.
// Folds into `checks` the largest squared distance of a sphere from `reference` (the
// positions at the last neighbour rebuild), the first sphere whose state is not
// finite, and the first that moved more than half its radius in this one step — no
// physical motion does that at a stable time step, so it is the mark of a blow-up.
// `planar`: plane motion (WorldSettings::planar) — F_z, T_x and T_y are dropped and
// v_z, ω_x and ω_y held at zero, so a sphere stays in its x–y plane.
// `simd_lanes`: kLanes spheres at a time (core/lanes.hpp), else one by one; the same
// bits either way. Ranges may be advanced by different threads at once.
void integrate_spheres(ParticleStore& s, std::size_t begin, std::size_t end, double dt, double local_damping,
                       bool planar, const std::vector<Vec3>& reference, bool simd_lanes, IntegrationResult& checks);

// Folds the checks of one range into those of all: max and min, so in any order.
void merge(IntegrationResult& into, const IntegrationResult& part);

}  // namespace sandwall
