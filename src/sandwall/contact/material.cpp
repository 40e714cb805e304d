#include "sandwall/contact/material.hpp"

#include <cmath>

#include "sandwall/core/error.hpp"

namespace sandwall {
namespace {

// The effective material of a pair, before it is cut into slot parameters.
struct PairParameters {
  NormalModel normal_model;
  double contact_modulus;
  double stiffness_ratio;
  double friction_coefficient;
  bool rolling;
  double rolling_stiffness;
  double rolling_limit;
  RollingLimitRadius rolling_limit_radius;
  bool twisting;
  double twisting_stiffness;
  double twisting_limit;
  // Hertz–Mindlin: E* and G* of the pair.
  double effective_modulus;
  double effective_shear_modulus;
};

// Hertz–Mindlin effective moduli: 1/E* = Σ(1−ν²)/E, 1/G* = Σ(2−ν)/G, G = E/(2(1+ν)).
void set_hertz_moduli(PairParameters& p, const Material& a, const Material& b) {
  const auto shear_modulus = [](const Material& m) { return m.contact_modulus / (2.0 * (1.0 + m.stiffness_ratio)); };
  p.effective_modulus = 1.0 / ((1.0 - a.stiffness_ratio * a.stiffness_ratio) / a.contact_modulus +
                               (1.0 - b.stiffness_ratio * b.stiffness_ratio) / b.contact_modulus);
  p.effective_shear_modulus =
      1.0 / ((2.0 - a.stiffness_ratio) / shear_modulus(a) + (2.0 - b.stiffness_ratio) / shear_modulus(b));
}

template <class Law>
Law fill(const PairParameters& p) {
  Law law;
  if constexpr (std::is_same_v<typename Law::NormalSlot, LinearNormal>) {
    law.normal.contact_modulus = p.contact_modulus;
    law.normal.stiffness_ratio = p.stiffness_ratio;
  } else {
    law.normal.effective_modulus = p.effective_modulus;
    law.normal.effective_shear_modulus = p.effective_shear_modulus;
  }
  if constexpr (std::is_same_v<typename Law::TangentialSlot, IncrementalTangential>)
    law.tangential.friction_coefficient = p.friction_coefficient;
  if constexpr (std::is_same_v<typename Law::RollingSlot, LinearRolling>) {
    law.rolling.stiffness_coefficient = p.rolling_stiffness;
    law.rolling.limit_coefficient = p.rolling_limit;
    law.rolling.lever_radius = p.rolling_limit_radius;
  }
  if constexpr (std::is_same_v<typename Law::TwistingSlot, LinearTwisting>) {
    law.twisting.stiffness_coefficient = p.twisting_stiffness;
    law.twisting.limit_coefficient = p.twisting_limit;
  }
  return law;
}

AnyContactLaw compose(const PairParameters& p) {
  const bool linear = p.normal_model == NormalModel::linear;
  if (p.twisting && !p.rolling)
    throw InputError("twisting resistance requires rolling resistance on the same contacts");
  if (p.twisting)
    return linear ? AnyContactLaw{fill<LinearRollingTwistingLaw>(p)}
                  : AnyContactLaw{fill<HertzMindlinRollingTwistingLaw>(p)};
  if (p.rolling)
    return linear ? AnyContactLaw{fill<LinearRollingLaw>(p)} : AnyContactLaw{fill<HertzMindlinRollingLaw>(p)};
  // A frictionless contact stores no history at all (the walls of a triaxial cell).
  if (p.friction_coefficient == 0.0)
    return linear ? AnyContactLaw{fill<FrictionlessLinearLaw>(p)} : AnyContactLaw{fill<FrictionlessHertzLaw>(p)};
  return linear ? AnyContactLaw{fill<LinearLaw>(p)} : AnyContactLaw{fill<HertzMindlinLaw>(p)};
}

}  // namespace

AnyContactLaw make_pair_law(const Material& a, const Material& b) {
  if (a.normal_model != b.normal_model)
    throw InputError("materials '" + a.name + "' and '" + b.name +
                     "' use different normal contact models; a pair must share one");
  if (a.rolling_limit_radius != b.rolling_limit_radius)
    throw InputError("materials '" + a.name + "' and '" + b.name +
                     "' limit the rolling moment with different levers; a pair must share one");
  PairParameters p{};
  p.normal_model = a.normal_model;
  p.contact_modulus = 2.0 * a.contact_modulus * b.contact_modulus / (a.contact_modulus + b.contact_modulus);
  p.stiffness_ratio = 0.5 * (a.stiffness_ratio + b.stiffness_ratio);
  p.friction_coefficient = std::tan(std::min(a.friction_angle, b.friction_angle));
  p.rolling = a.rolling && b.rolling;
  p.rolling_stiffness = 0.5 * (a.rolling_stiffness + b.rolling_stiffness);
  p.rolling_limit = 0.5 * (a.rolling_limit + b.rolling_limit);
  p.rolling_limit_radius = a.rolling_limit_radius;
  p.twisting = a.twisting && b.twisting;
  p.twisting_stiffness = 0.5 * (a.twisting_stiffness + b.twisting_stiffness);
  p.twisting_limit = 0.5 * (a.twisting_limit + b.twisting_limit);
  set_hertz_moduli(p, a, b);
  return compose(p);
}

AnyContactLaw make_wall_law(const Material& m, const WallSurface& wall) {
  PairParameters p{};
  p.normal_model = m.normal_model;
  p.contact_modulus = m.contact_modulus;
  p.stiffness_ratio = m.stiffness_ratio;
  p.friction_coefficient = std::tan(wall.friction_angle);
  p.rolling = m.rolling && wall.rolling;
  p.rolling_stiffness = m.rolling_stiffness;
  p.rolling_limit = m.rolling_limit;
  p.rolling_limit_radius = m.rolling_limit_radius;
  p.twisting = m.twisting && wall.rolling;
  p.twisting_stiffness = m.twisting_stiffness;
  p.twisting_limit = m.twisting_limit;
  set_hertz_moduli(p, m, m);
  return compose(p);
}

}  // namespace sandwall
