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

class WallShearTest : public SpecimenTest {
 public:
  // Reads every key from `config` (rejecting unknown ones) and opens the run directory
  // of a fresh run, or `resume_dir` to continue its interrupted run from its last
  // checkpoint (bit-identical to a run that was never interrupted; without one,
  // shearing again from the saved specimen). `config` is then the run's
  // config.effective.toml with run.output set to `resume_dir`; `assignments`: keys
  // of kResumeSettable set for the rest of the run, each allowed only where the run
  // goes on exactly as a fresh run with it would have gone (otherwise an InputError
  // saying why); config.effective.toml then records them.
  WallShearTest(Config& config, const LabTestOptions& options, const std::optional<std::string>& resume_dir = {},
                const std::vector<std::string>& assignments = {});
  ~WallShearTest() override;

  World& world() override;
  ShearBox& box();

 protected:
  void place_fresh() override;
  std::string placing_line() const override;
  std::string packing_line() const override;
  void shear() override;
  void summarise() override;

 private:
  struct Impl;
  WallShearTest(std::unique_ptr<Impl> impl, Config& config, const LabTestOptions& options,
                const std::optional<std::string>& resume_dir, const std::vector<std::string>& assignments);
  std::unique_ptr<Impl> impl_;
};

// The shear box a configuration describes, as it is before preparation (the walls
// and grains a saved state of that run is loaded into).
ShearBox wall_shear_box(Config& config);

// The test in the registry (lab_test_registry.hpp).
LabTestKind wall_shear_kind();

}  // namespace sandwall
