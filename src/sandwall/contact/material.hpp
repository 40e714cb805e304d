// Material: the grain parameters of the paper's Table 1, and the rules that turn two
// materials (or a material and a wall surface) into the contact law of that pair.
// Laws are composed here, once, when the World is built; an invalid combination is
// an InputError before the first step.
#pragma once

#include <numbers>
#include <string>

#include "sandwall/contact/laws/contact_law.hpp"

namespace sandwall {

// An angle given in degrees (as configurations give them), in radians (as the engine
// works): from_degrees(18.0) is Table 1's μ.
constexpr double from_degrees(double deg) { return deg * std::numbers::pi / 180.0; }
// The other way, in the one form every output uses (its bits are the records').
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double to_degrees(double rad) { return rad * kRadToDeg; }

enum class NormalModel { linear, hertz_mindlin };

// Defaults are the paper's Table 1.
struct Material {
  std::string name = "sand";
  double density = 2600.0;                     // kg/m³, ρ
  double contact_modulus = 300e6;              // Pa, E_c
  double stiffness_ratio = 0.3;                // -, ν_c = K_s/K_n (Poisson's ratio for Hertz–Mindlin)
  double friction_angle = from_degrees(18.0);  // rad, μ
  bool rolling = true;
  double rolling_stiffness = 0.7;                                      // -, β
  double rolling_limit = 0.4;                                          // -, η
  RollingLimitRadius rolling_limit_radius = RollingLimitRadius::mean;  // the lever of η (eq. 6)
  bool twisting = false;
  double twisting_stiffness = 0.0;  // -, β_tw
  double twisting_limit = 0.0;      // -, η_tw
  NormalModel normal_model = NormalModel::linear;
};

// How a rigid wall touches spheres (docs/physics.md "Sphere–wall contact"): the wall
// stands in for a sphere of radius k·R; k = 2 is YADE's facet convention.
struct WallSurface {
  double friction_angle = from_degrees(18.0);  // rad, μ_w (paper: μ_sw = μ)
  bool rolling = true;                         // rolling resistance at this wall's contacts
  double radius_ratio = 2.0;                   // -, k
  bool infinite_radius = false;                // k = "infinite": a flat half-space
};

// The law between spheres of materials a and b. Mixing rules for unlike materials:
// E_c harmonic mean, ν_c, β, η arithmetic means, friction the smaller angle; rolling
// and twisting only when both materials have them. Different normal models cannot be
// mixed (InputError), nor different rolling levers.
AnyContactLaw make_pair_law(const Material& a, const Material& b);

// The law between a sphere of material m and a wall surface: the sphere's stiffness
// parameters with the wall's friction angle and rolling switch.
AnyContactLaw make_wall_law(const Material& m, const WallSurface& wall);

}  // namespace sandwall
