// Normal slot of the contact law: the repulsive force along n and the stiffnesses
// that the tangential and rolling slots build on. No tension: the force is only
// evaluated while the overlap U is positive.
#pragma once

#include <cmath>

#include "sandwall/contact/kinematics.hpp"

namespace sandwall {

template <class R>
struct BasicNormalResponse {
  R force = 0.0;                 // N, |F_n|
  R stiffness = 0.0;             // N/m, dF_n/dU (time-step estimate)
  R tangential_stiffness = 0.0;  // N/m, K_s used incrementally by eq. (2)
};
using NormalResponse = BasicNormalResponse<double>;

// The paper's eq. (1) with K_n = E_c·2R_AR_B/(R_A+R_B) = 2·E_c·R*, and K_s = ν_c·K_n.
struct LinearNormal {
  struct Params {
    double contact_modulus = 300e6;  // Pa, E_c
    double stiffness_ratio = 0.3;    // -, ν_c = K_s/K_n
  };
  template <class R, class V>
  SANDWALL_LANE_INLINE static BasicNormalResponse<R> respond(const Params& p, const BasicContactKinematics<R, V>& k) {
    const R kn = 2.0 * p.contact_modulus * k.effective_radius;
    return {kn * k.overlap, kn, p.stiffness_ratio * kn};
  }
};

// Hertz–Mindlin (paper §3 comparison law, docs/physics.md): F_n = 4/3·E*·√R*·U^{3/2},
// tangent normal stiffness 2·E*·√(R*·U), tangential stiffness 8·G*·√(R*·U).
struct HertzMindlinNormal {
  struct Params {
    double effective_modulus = 0.0;        // Pa, E* with 1/E* = (1−ν_A²)/E_A + (1−ν_B²)/E_B
    double effective_shear_modulus = 0.0;  // Pa, G* with 1/G* = (2−ν_A)/G_A + (2−ν_B)/G_B
  };
  template <class R, class V>
  SANDWALL_LANE_INLINE static BasicNormalResponse<R> respond(const Params& p, const BasicContactKinematics<R, V>& k) {
    using std::sqrt;
    const R contact_radius = sqrt(k.effective_radius * k.overlap);  // a = √(R*·U)
    return {4.0 / 3.0 * p.effective_modulus * contact_radius * k.overlap, 2.0 * p.effective_modulus * contact_radius,
            8.0 * p.effective_shear_modulus * contact_radius};
  }
};

}  // namespace sandwall
