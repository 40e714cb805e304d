// The critical time step (docs/physics.md "Time integration"): every sphere as a mass
// on the springs of its contacts, √(m_i / Σ K_n) for translation and
// √(I_i / Σ (K_s·l² + K_r)) for rotation, the smallest over all spheres; before any
// contact exists, the P-wave estimate min R·√(ρ/E_c).
//
// The overlap check rides along, as every contact's overlap is computed here anyway:
// a sphere pair or a sphere and a wall overlapping by more than
// time.max_overlap_fraction of the (smaller) radius is a NumericalError — the contacts
// no longer hold the grains apart (docs/engine.md "Blow-up guards").
#pragma once

#include "sandwall/world/world.hpp"

namespace sandwall {

// The estimate's parts, each a minimum over spheres, so that the parts of a specimen
// split between processes combine into the whole one's value whatever the split
// (a ghost's sums miss contacts and give a larger step, which a minimum ignores).
struct CriticalStepParts {
  double contact_step = 0.0;  // s, min over spheres in contact (∞ when none is)
  bool any_contact = false;
  double p_wave_step = 0.0;  // s, min R·√(ρ/E_c) over all spheres (∞ when none)
};
CriticalStepParts critical_time_step_parts(const World& world);
// s: the contact estimate, the P-wave one before any contact, 1e-6 for no sphere.
double combine_critical_time_step(const CriticalStepParts& parts);

// s, from the World's current contacts (and, for a World that is one part of a
// decomposed specimen, from every part's).
double estimate_critical_time_step(const World& world);

}  // namespace sandwall
