// Rolling slot: an elastic-plastic moment resisting the relative rolling of the pair.
#pragma once

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/contact/laws/normal.hpp"

namespace sandwall {

// The paper's eqs. (5)–(6): Δθ_r = [(ω_B−ω_A) − ((ω_B−ω_A)·n)·n]·dt,
// M_r ← M_r,prev − K_r·Δθ_r with K_r = β·K_s·R_A·R_B, |M_r| ≤ η·lever·|F_n| with
// lever = (R_A+R_B)/2 (or min(R_A, R_B), precomputed in the kinematics).
struct LinearRolling {
  static constexpr bool has_history = true;
  struct Params {
    double stiffness_coefficient = 0.7;  // -, β
    double limit_coefficient = 0.4;      // -, η
  };
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params& p, const BasicContactKinematics<R, V>& k,
                                          const BasicNormalResponse<R>& n, BasicContactHistory<R, V>& h, double dt) {
    const R rolling_stiffness = p.stiffness_coefficient * n.tangential_stiffness * k.radius_product;
    const V rolling_increment = R(dt) * tangential_part(k.relative_spin, k.normal);
    h.rolling_moment -= rolling_stiffness * rolling_increment;
    limit_length(h.rolling_moment, p.limit_coefficient * k.rolling_lever * n.force);
  }
};

struct NoRolling {
  static constexpr bool has_history = false;
  struct Params {};
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params&, const BasicContactKinematics<R, V>&,
                                          const BasicNormalResponse<R>&, BasicContactHistory<R, V>&, double) {}
};

}  // namespace sandwall
