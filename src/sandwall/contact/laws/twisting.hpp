// Twisting slot: an elastic-plastic moment about the normal resisting relative spin.
// Off by default (docs/physics.md); when on it is the rolling law applied to the normal
// component of the relative spin, with its own coefficients β_tw, η_tw (η_tw = ∞:
// elastic without limit, as YADE's CohFrictMat by default).
#pragma once

#include <cmath>

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/contact/laws/normal.hpp"

namespace sandwall {

struct LinearTwisting {
  static constexpr bool has_history = true;
  struct Params {
    double stiffness_coefficient = 0.0;  // -, β_tw
    double limit_coefficient = 0.0;      // -, η_tw
  };
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params& p, const BasicContactKinematics<R, V>& k,
                                          const BasicNormalResponse<R>& n, BasicContactHistory<R, V>& h, double dt) {
    const R twisting_stiffness = p.stiffness_coefficient * n.tangential_stiffness * k.radius_product;
    h.twisting_moment -= twisting_stiffness * dot(k.relative_spin, k.normal) * dt;
    // η_tw = ∞: elastic without limit (∞·0 would be NaN at a contact without force).
    if (std::isfinite(p.limit_coefficient))
      limit_magnitude(h.twisting_moment, p.limit_coefficient * k.rolling_lever * n.force);
  }
};

struct NoTwisting {
  static constexpr bool has_history = false;
  struct Params {};
  template <class R, class V>
  SANDWALL_LANE_INLINE static void update(const Params&, const BasicContactKinematics<R, V>&,
                                          const BasicNormalResponse<R>&, BasicContactHistory<R, V>&, double) {}
};

}  // namespace sandwall
