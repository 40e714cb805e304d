// StressServo: holds a target normal stress on a wall by moving it along its normal —
// a plane's own, or `normal` for a flat mesh (docs/physics.md "Quasi-static control"):
// each step the wall moves by
//   Δ = g·(F_measured − F_target)/K_wall,
// away from the sand when the measured force exceeds the target, K_wall = Σ K_n of the
// wall's current contacts, |Δ| ≤ v_max·dt. With no contact the wall approaches the sand
// at v_max. The target force is the stress times the wall's current loaded area,
// which the owner supplies (a box face shrinks as the other walls move).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>

#include "sandwall/world/world.hpp"

namespace sandwall {

struct StressServo {
  std::size_t wall = 0;
  double target_stress = 0.0;                // Pa, compression positive
  double gain = 0.2;                         // -, g in (0, 1]
  double max_speed = 0.1;                    // m/s, v_max
  std::function<double(const World&)> area;  // m², loaded area of the wall now
  std::optional<Vec3> normal;                // unit, into the sand; a plane's own when unset

  // Stress the sand exerts on the wall now (Pa, compression positive).
  double measured_stress(const World& world) const;
  // Sets the wall's velocity for the coming step (a World controller).
  void operator()(World& world) const;
};

}  // namespace sandwall
