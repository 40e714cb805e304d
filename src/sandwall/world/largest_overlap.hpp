// The largest overlap in a World, as a fraction of the smaller radius of the pair
// (or of the sphere's radius for a wall contact) — the measure of the blow-up guard
// (WorldSettings::max_overlap_fraction), read here without stopping anything: a
// preparation asks it to hold its grains' growth before they jam (grain_growth.hpp).
#pragma once

#include "sandwall/world/world.hpp"

namespace sandwall {

// 0 where nothing touches. Over the contacts of the World's last step.
double largest_overlap_fraction(const World& world);

}  // namespace sandwall
