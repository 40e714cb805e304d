// The direct wall shear test (paper §4–5, Figs. 3–9, 26–27; docs/validation.md §3): sand
// sheared along a saw-tooth rough wall in a parallelly guided shear box under
// constant normal stress, as the stages of lab_test.hpp:
//   place        the grains placed in the box (random and grown, or a grid), or a
//                packing or a saved specimen loaded;
//   compact      the top wall servo-compacts to σn with μ_c (searched for a target
//                e0), settling;
//   consolidate  the friction set to μ, settled again at σn (a packing: where it asks
//                to be); the specimen is saved here;
//   shear        the box (side and top walls) moves along +x at constant velocity to
//                the final displacement while the top wall holds σn; leaked grains
//                removed;
//   summarise    φw,max, φw,res, εv from the recorded series.
// Writes series.csv, summary.json, specimen.state, log.txt, plots and the effective
// configuration into the run directory; the preparation and the shear checkpoint.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/shear_box.hpp"
#include "sandwall/scenarios/specimen_test.hpp"

namespace sandwall {

// The test as the Python module sees it: its box, between stages. A test is opened
// through the registry (wall_shear_kind); every key is read from its configuration
// (an unknown one refused), and a resume continues from the last checkpoint, bit for
// bit (specimen_test.hpp).
class WallShearTest : public SpecimenTest {
 public:
  virtual ShearBox& box() = 0;

 protected:
  using SpecimenTest::SpecimenTest;
};

// The shear box a configuration describes, as it is before preparation (the walls
// and grains a saved state of that run is loaded into).
ShearBox wall_shear_box(Config& config);

// The test in the registry (lab_test_registry.hpp).
LabTestKind wall_shear_kind();

}  // namespace sandwall
