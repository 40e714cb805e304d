// ContactLaw: one normal, tangential, rolling and twisting slot composed into the
// law of one material pair (after LAMMPS GRANULAR's sub-models). The
// composition is a type, so the force loop is compiled once per composition with no
// dispatch inside it; AnyContactLaw lists the compositions a configuration may pick.
//
// How to add a contact model (say a new normal law):
//   1. Write the slot beside its kind (laws/normal.hpp): a struct with its `Params`
//      (SI, the defaults of docs/physics.md) and a static `respond` generic over one
//      contact (double, Vec3) and kLanes contacts (LaneReal, Vec3Lanes) — the same
//      arithmetic both ways, no branch on data (use `select`), citing its equation.
//      A tangential, rolling or twisting slot has `update(params, kinematics, normal,
//      history, dt)` and `has_history` instead; its history lives in
//      BasicContactHistory (kinematics.hpp) and in the state file's columns.
//   2. Compose it: a `using …Law = ContactLaw<…>` below, and add it to AnyContactLaw.
//   3. Fill its Params from the Material (contact/material.cpp, `fill` and
//      `compose`), and give the Material the field that selects it; the
//      configuration key goes to scenarios/common_config.cpp (`[material]`) and
//      docs/configuration.md.
//   4. Test it against a closed form (tests/physics/: a head-on collision, an
//      incline) and with lanes on and off (the same bits).
#pragma once

#include <variant>

#include "sandwall/contact/kinematics.hpp"
#include "sandwall/contact/laws/normal.hpp"
#include "sandwall/contact/laws/rolling.hpp"
#include "sandwall/contact/laws/tangential.hpp"
#include "sandwall/contact/laws/twisting.hpp"
#include "sandwall/contact/tangent_plane.hpp"

namespace sandwall {

template <class Normal, class Tangential, class Rolling, class Twisting>
struct ContactLaw {
  using NormalSlot = Normal;
  using TangentialSlot = Tangential;
  using RollingSlot = Rolling;
  using TwistingSlot = Twisting;

  typename Normal::Params normal{};
  typename Tangential::Params tangential{};
  typename Rolling::Params rolling{};
  typename Twisting::Params twisting{};

  // Advances the history of a touching contact by one step and returns the force and
  // moment on B; the same code for one contact (double, Vec3) and for kLanes
  // contacts (LaneReal, Vec3Lanes).
  template <class R, class V>
  SANDWALL_LANE_INLINE BasicContactResponse<R, V> apply(const BasicContactKinematics<R, V>& k,
                                                        BasicContactHistory<R, V>& h, double dt) const {
    const BasicNormalResponse<R> n = Normal::respond(normal, k);
    if constexpr (Tangential::has_history || Rolling::has_history) {
      const BasicTangentPlaneCarry<R, V> carry(h.previous_normal, k.normal, k.mean_normal_spin * dt);
      if constexpr (Tangential::has_history) h.shear_force = carry(h.shear_force);
      if constexpr (Rolling::has_history) h.rolling_moment = carry(h.rolling_moment);
    }
    h.previous_normal = k.normal;
    Tangential::update(tangential, k, n, h, dt);
    Rolling::update(rolling, k, n, h, dt);
    Twisting::update(twisting, k, n, h, dt);

    BasicContactResponse<R, V> r;
    r.force_on_b = n.force * k.normal + h.shear_force;
    r.moment_on_b = h.rolling_moment + h.twisting_moment * k.normal;
    r.normal_force = n.force;
    r.normal_stiffness = n.stiffness;
    r.tangential_stiffness = n.tangential_stiffness;
    return r;
  }
};

using LinearLaw = ContactLaw<LinearNormal, IncrementalTangential, NoRolling, NoTwisting>;
using LinearRollingLaw = ContactLaw<LinearNormal, IncrementalTangential, LinearRolling, NoTwisting>;
using LinearRollingTwistingLaw = ContactLaw<LinearNormal, IncrementalTangential, LinearRolling, LinearTwisting>;
using HertzMindlinLaw = ContactLaw<HertzMindlinNormal, IncrementalTangential, NoRolling, NoTwisting>;
using HertzMindlinRollingLaw = ContactLaw<HertzMindlinNormal, IncrementalTangential, LinearRolling, NoTwisting>;
using HertzMindlinRollingTwistingLaw =
    ContactLaw<HertzMindlinNormal, IncrementalTangential, LinearRolling, LinearTwisting>;
using FrictionlessLinearLaw = ContactLaw<LinearNormal, NoTangential, NoRolling, NoTwisting>;
using FrictionlessHertzLaw = ContactLaw<HertzMindlinNormal, NoTangential, NoRolling, NoTwisting>;

// The compositions a configuration can choose. Twisting without rolling is left out
// on purpose: the paper's model never uses it and it would only double the list.
using AnyContactLaw =
    std::variant<LinearRollingLaw, LinearLaw, LinearRollingTwistingLaw, HertzMindlinRollingLaw, HertzMindlinLaw,
                 HertzMindlinRollingTwistingLaw, FrictionlessLinearLaw, FrictionlessHertzLaw>;

}  // namespace sandwall
