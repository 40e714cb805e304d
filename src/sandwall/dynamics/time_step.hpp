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

// s, from the World's current contacts.
double estimate_critical_time_step(const World& world);

}  // namespace sandwall
