// Measures of how close an assembly is to static equilibrium.
#pragma once

#include "sandwall/world/world.hpp"

namespace sandwall {

// Unbalanced force ratio: mean |resultant force on a grain| (a free sphere, or a
// clump as one body) over mean |contact force| (YADE's unbalancedForce). Tends to 0 at equilibrium; 1 means nothing
// balances. Reads the resultants of the last step (gravity included, damping excluded).
double unbalanced_force_ratio(const World& world);

// Coordination number c = 2·N_contacts / N_grains (sphere–sphere contacts; a clump is
// one grain, its members' contacts with other grains its own).
double coordination_number(const World& world);

// The spheres of the whole specimen.
std::size_t sphere_count(const World& world);

// Each measure of a World that is one part of a decomposed specimen is the whole
// specimen's, the same on every part, to the bit (collective then): the sums run in
// the order one process adds them (DomainExchange::sum_in_order).

}  // namespace sandwall
