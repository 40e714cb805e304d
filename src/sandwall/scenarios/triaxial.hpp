// The triaxial compression test (paper §3, Fig. 2; docs/validation.md §2), the calibration
// of the grain parameters, as the stages of lab_test.hpp:
//   place        the grains placed in the cell (random and grown, or a grid), or a
//                packing or a saved specimen loaded;
//   compact      servo compaction of the six walls to σc with μ_c (searched for a
//                target e0);
//   consolidate  the friction set to μ, settled again at σc (a packing: settled at σc
//                where it asks to be); the specimen is saved here;
//   shear        top and bottom walls approach at a constant axial strain rate while
//                the four lateral walls hold σc, until the final axial strain;
//   summarise    E, ν, φ_max, ψ from the recorded series.
// Writes series.csv, summary.json, specimen.state and the effective configuration into
// the run directory.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/cube_specimen.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/specimen_test.hpp"

namespace sandwall {

// The test as the Python module sees it: its cell, between stages. A test is opened
// through the registry (triaxial_kind); every key is read from its configuration (an
// unknown one refused), and a resume continues from the last checkpoint, bit for bit
// (specimen_test.hpp).
class TriaxialTest : public SpecimenTest {
 public:
  virtual CubeSpecimen& specimen() = 0;

 protected:
  using SpecimenTest::SpecimenTest;
};

// The cell a configuration describes, as it is before preparation (the walls and
// grains a saved state of that run is loaded into).
CubeSpecimen triaxial_cube(Config& config);

// The test in the registry (lab_test_registry.hpp).
LabTestKind triaxial_kind();

}  // namespace sandwall
