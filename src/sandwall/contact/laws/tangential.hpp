// Tangential slot: incremental elastic shear force with a Coulomb limit.
#pragma once

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/contact/laws/normal.hpp"

namespace sandwall {

// The paper's eqs. (2)–(4): F_s ← F_s,prev − K_s·v_t·dt (the history already carried
// into the current tangent plane), then |F_s| ≤ |F_n|·tan μ by scaling.
struct IncrementalTangential {
  static constexpr bool has_history = true;
  struct Params {
    double friction_coefficient = 0.0;  // -, tan μ
  };
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params& p, const BasicContactKinematics<R, V>& k,
                                          const BasicNormalResponse<R>& n, BasicContactHistory<R, V>& h, double dt) {
    h.shear_force -= (n.tangential_stiffness * dt) * k.tangential_velocity;
    limit_length(h.shear_force, n.force * p.friction_coefficient);
  }
};

// No tangential force at all (a frictionless contact that never stores history).
struct NoTangential {
  static constexpr bool has_history = false;
  struct Params {};
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params&, const BasicContactKinematics<R, V>&,
                                          const BasicNormalResponse<R>&, BasicContactHistory<R, V>&, double) {}
};

}  // namespace sandwall
