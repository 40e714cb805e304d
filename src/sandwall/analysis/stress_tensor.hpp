// Average stress of the granular assembly from its contact forces (paper eq. 8,
// docs/physics.md "Micro-to-macro"), compression positive:
//   σ_ij = −(1/V)·Σ_p Σ_c (x_c − x_p)_i·f^c_j,
// summed here over every sphere and its sphere and wall contacts. For a sphere pair the
// two terms combine to (1/V)·d_i·F_j with d = x_B − x_A and F the force on B.
#pragma once

#include <array>

#include "sandwall/world/world.hpp"

namespace sandwall {

using Tensor3 = std::array<std::array<double, 3>, 3>;

// volume: m³, the volume the stress is averaged over (e.g. the box between the walls).
Tensor3 average_stress(const World& world, double volume);

}  // namespace sandwall
