// The triaxial compression test (paper §3, Fig. 2; docs/validation.md §2), the calibration
// of the grain parameters. Stages, each a method of the driver:
//   prepare    grid placement and servo compaction to σc with μ_c (searched for a
//              target e0), or a saved specimen loaded;
//   isotropic  friction set to μ, settled again at σc (the specimen is saved here);
//   shear      top and bottom walls approach at a constant axial strain rate while the
//              four lateral walls hold σc, until the final axial strain.
// Writes series.csv, summary.json, specimen.state and the effective configuration into
// the run directory.
#pragma once

#include <string>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/cube_specimen.hpp"

namespace sandwall {

struct TriaxialOptions {
  bool progress = true;
  bool plots = true;            // run tools/plot/triaxial.py at the end
  bool reuse_specimen = false;  // (resume) start from the run directory's specimen.state
  bool overwrite = false;       // replace a run already in the run directory
};

// Reads every key from `config` (rejecting unknown ones), then runs unless `check_only`.
// Returns the run directory.
std::string run_triaxial(Config& config, bool check_only, const TriaxialOptions& options = {});

// Continues an interrupted run in `run_dir` from its last checkpoint (bit-identical to
// a run that was never interrupted); without a checkpoint, shears again from the saved
// specimen, and without that, starts over. SIGINT/SIGTERM write a checkpoint and stop.
// `config` is the run's config.effective.toml with run.output set to `run_dir`.
std::string resume_triaxial(Config& config, const std::string& run_dir, const TriaxialOptions& options = {});

// The cell a configuration describes, as it is before preparation (the walls and
// grains a saved state of that run is loaded into).
CubeSpecimen triaxial_cube(Config& config);

}  // namespace sandwall
