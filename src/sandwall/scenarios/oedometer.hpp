// The oedometer test: one-dimensional compression of the sand in a rigid box with
// frictionless lateral walls — or, with oedometer.lateral = "periodic", in a cell
// periodic in x and z (periodic_cell.hpp), its σh the grains' own —
// (docs/studies/oedometer.md), the stages of lab_test.hpp on the one preparation
// (specimen_test.hpp):
//   place, compact, consolidate  the cube's (the triaxial cell's) preparation at the
//                initial stress σv0, isotropic; the periodic cell's under its top
//                wall alone (one-dimensional);
//   shear        the lateral and bottom walls fixed, the top wall moves down at a
//                constant strain rate until σv reaches its maximum, then back up at
//                the same rate until σv falls to the unloading stress;
//   summarise    the e–log σv curve's compression and swelling indices, the
//                constrained modulus of loading and unloading, and K0 = σh/σv on
//                the loading branch beside Jaky's 1 − sin φ.
// Writes series.csv, summary.json, specimen.state and the effective configuration
// into the run directory.
#pragma once

#include "sandwall/scenarios/cube_specimen.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/periodic_cell.hpp"
#include "sandwall/scenarios/specimen_test.hpp"

namespace sandwall {

// The test as the Python module sees it: its box, between stages (opened through the
// registry, oedometer_kind).
class OedometerTest : public SpecimenTest {
 public:
  // The stress on the World's wall `wall` (Pa, compression positive): the cube's six
  // in their order, or the periodic cell's y− and y+.
  virtual double wall_stress(std::size_t wall) const = 0;
  virtual Vec3 size() const = 0;            // m, of the box (a periodic cell: its periods in x and z)
  virtual double void_ratio() const = 0;    // -, of the box
  virtual bool periodic_sides() const = 0;  // oedometer.lateral = "periodic"

 protected:
  using SpecimenTest::SpecimenTest;
};

// The test in the registry (lab_test_registry.hpp).
LabTestKind oedometer_kind();

}  // namespace sandwall
