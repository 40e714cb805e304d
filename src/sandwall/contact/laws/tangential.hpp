// Tangential slot: incremental elastic shear force with a Coulomb limit.
#pragma once

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/contact/laws/normal.hpp"

namespace sandwall {

// Seed paper eqs. (2)–(4): F_s ← F_s,prev − K_s·v_t·dt (the history already carried
// into the current tangent plane), then |F_s| ≤ |F_n|·tan μ by scaling.
struct IncrementalTangential {
  static constexpr bool has_history = true;
  struct Params {
    double friction_coefficient = 0.0;  // -, tan μ
  };
  static void update(const Params& p, const ContactKinematics& k, const NormalResponse& n, ContactHistory& h,
                     double dt) {
    h.shear_force -= (n.tangential_stiffness * dt) * k.tangential_velocity;
    const double limit = n.force * p.friction_coefficient;
    const double magnitude2 = norm2(h.shear_force);
    if (magnitude2 > limit * limit) h.shear_force *= limit / std::sqrt(magnitude2);
  }
};

// No tangential force at all (a frictionless contact that never stores history).
struct NoTangential {
  static constexpr bool has_history = false;
  struct Params {};
  static void update(const Params&, const ContactKinematics&, const NormalResponse&, ContactHistory&, double) {}
};

}  // namespace sandwall
