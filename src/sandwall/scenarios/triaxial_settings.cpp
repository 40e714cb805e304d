#include "sandwall/scenarios/triaxial_settings.hpp"

#include <cmath>

namespace sandwall {
namespace {

using K = ConfigKey;
const TriaxialParams kDefaults;
constexpr const char* kTest = "triaxial";

const K kConfining = K::real_key("triaxial.confining_stress", kDefaults.confining_stress, Bounds::positive(), "Pa",
                                 "σc, also the compaction stress");
const K kInertial =
    K::real_key("triaxial.inertial_number", 1e-4, Bounds::positive(), "-", "sets ε̇ = I/(d50·√(ρ/σc)) …");
const K kRate =
    K::real_key("triaxial.axial_strain_rate", 0.1, Bounds::positive(), "1/s", "… or give ε̇ directly (not both)")
        .shown("—");
const K kFinal = K::real_key("triaxial.final_axial_strain", kDefaults.final_strain, Bounds{0.0, 0.5, true, false}, "-",
                             "where the compression ends");
const K kRecord = K::real_key("triaxial.record_strain", kDefaults.record_strain, Bounds::positive(), "-",
                              "records every this much ε1 after `fine_until`");
const K kFineRecord = K::real_key("triaxial.fine_record_strain", kDefaults.fine_record_strain, Bounds::positive(), "-",
                                  "records every this much ε1 up to `fine_until`");
const K kFineUntil = K::real_key("triaxial.fine_until", kDefaults.fine_until, Bounds::non_negative(), "-",
                                 "the end of the fine records");
const K kElastic = K::real_key("triaxial.elastic_strain", kDefaults.elastic_strain, Bounds::positive(), "-",
                               "E and ν fitted over ε1 ∈ [0, this]")
                       .allowing("> 0, < final");
const K kDilatancy = K::real_key("triaxial.dilatancy_window", kDefaults.dilatancy_window, Bounds::positive(), "-",
                                 "width of the moving fit for the dilation rate");
const K kRamp = K::real_key("triaxial.ramp_strain", kDefaults.ramp_strain, Bounds::non_negative(), "-",
                            "ε1 over which the axial walls speed up linearly in time to the strain rate (at full speed "
                            "from the first step q rose in stress-wave steps, and E over the first 0.1 % depended on "
                            "where a step fell); 0: full speed at once");
// The cell's walls: smooth and without rolling resistance by default (paper §3).
const WallSurfaceKeys kWalls = wall_surface_keys("triaxial.wall_", 0.0, false, "the cell's six walls");

}  // namespace

TriaxialParams read_triaxial_settings(Config& c) {
  TriaxialParams p;
  read_cube_grains(c, p, kTest);
  p.confining_stress = read_key(c, kConfining);
  read_cube_preparation(c, p, kTest, p.confining_stress, kWalls);
  const double d50 = p.d50();
  const bool has_rate = c.has(kRate.name), has_i = c.has(kInertial.name);
  if (has_rate && has_i)
    c.fail(kInertial.name, "give triaxial.axial_strain_rate or triaxial.inertial_number, not both");
  if (has_rate) {
    p.strain_rate = read_key(c, kRate);
  } else {
    // I = ε̇·d50·√(ρ/p) at p = σc (docs/physics.md "Quasi-static control").
    p.strain_rate = read_key(c, kInertial) / (d50 * std::sqrt(p.material.density / p.confining_stress));
  }
  p.final_strain = read_key(c, kFinal);
  p.record_strain = read_key(c, kRecord);
  p.fine_record_strain = read_key(c, kFineRecord);
  p.fine_until = read_key(c, kFineUntil);
  p.elastic_strain = read_key(c, kElastic);
  p.dilatancy_window = read_key(c, kDilatancy);
  p.ramp_strain = read_key(c, kRamp);
  if (p.elastic_strain >= p.final_strain) c.fail(kElastic.name, "must be smaller than triaxial.final_axial_strain");
  c.reject_unknown();
  return p;
}

std::vector<const ConfigKey*> triaxial_keys() {
  return {&kConfining, &kInertial,  &kRate, &kFinal,          &kRecord,        &kFineRecord,     &kFineUntil,
          &kElastic,   &kDilatancy, &kRamp, &kWalls.friction, &kWalls.rolling, &kWalls.stiffness};
}

}  // namespace sandwall
