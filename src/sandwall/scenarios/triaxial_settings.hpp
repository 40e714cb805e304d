// The triaxial test's settings (docs/configuration.md "[triaxial]"): everything it
// reads from its configuration, defaults written once, each key checked where
// `check` sees it.
#pragma once

#include <vector>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/cube_test_settings.hpp"

namespace sandwall {

struct TriaxialParams : CubeTestSettings {
  double confining_stress = 200e3;   // Pa, σc
  double strain_rate = 0.0;          // 1/s, axial
  double final_strain = 0.10;        // -
  double record_strain = 1e-4;       // -, between records
  double fine_record_strain = 1e-5;  // -, between records up to fine_until
  double fine_until = 5e-3;          // -
  double elastic_strain = 1e-3;      // -, E and ν fitted over ε1 ∈ [0, this]
  double dilatancy_window = 0.01;    // -
  double ramp_strain = 1e-4;         // -, ε1 over which the axial walls speed up to their rate
};

// Reads every key from `c` (rejecting unknown ones).
TriaxialParams read_triaxial_settings(Config& c);
// The declarations of the test's own keys ([triaxial]).
std::vector<const ConfigKey*> triaxial_keys();

}  // namespace sandwall
