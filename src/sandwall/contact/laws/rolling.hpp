// Rolling slot: an elastic-plastic moment resisting the relative rolling of the pair.
#pragma once

#include <algorithm>

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/contact/laws/normal.hpp"

namespace sandwall {

// Which lever arm limits the rolling moment (docs/physics.md): the paper's mean radius
// (R_A+R_B)/2 by default, or YADE's min(R_A, R_B).
enum class RollingLimitRadius { mean, min };

// The paper's eqs. (5)–(6): Δθ_r = [(ω_B−ω_A) − ((ω_B−ω_A)·n)·n]·dt,
// M_r ← M_r,prev − K_r·Δθ_r with K_r = β·K_s·R_A·R_B, |M_r| ≤ η·lever·|F_n| with
// lever = (R_A+R_B)/2, the paper's, or min(R_A, R_B), YADE's (docs/physics.md).
struct LinearRolling {
  static constexpr bool has_history = true;
  struct Params {
    double stiffness_coefficient = 0.7;                          // -, β
    double limit_coefficient = 0.4;                              // -, η
    RollingLimitRadius lever_radius = RollingLimitRadius::mean;  // which lever of eq. (6)
  };
  // The lever of eq. (6) for radii R_A, R_B (a wall: B is the sphere it stands in
  // for); the kinematics carry it to `update`.
  template <class R>
  SANDWALL_LANE_INLINE static R lever(const Params& p, const R& ra, const R& rb) {
    using std::min;
    return p.lever_radius == RollingLimitRadius::mean ? R(0.5 * (ra + rb)) : R(min(ra, rb));
  }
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
  template <class R>
  SANDWALL_LANE_INLINE static R lever(const Params&, const R&, const R&) {
    return R(0.0);  // no rolling moment to limit
  }
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params&, const BasicContactKinematics<R, V>&,
                                          const BasicNormalResponse<R>&, BasicContactHistory<R, V>&, double) {}
};

}  // namespace sandwall
