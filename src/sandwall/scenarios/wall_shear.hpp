// The direct wall shear test (paper §4–5, Figs. 3–9, 26–27; docs/validation.md §3): sand
// sheared along a saw-tooth rough wall in a parallelly guided shear box under
// constant normal stress. Stages, each a part of the driver:
//   prepare  grid placement in the box, the top wall servo-compacts to σn with μ_c
//            (searched for a target e0), settling; or a saved specimen loaded;
//   normal   friction set to μ, settled again at σn (the specimen is saved here);
//   shear    the box (side and top walls) moves along +x at constant velocity to the
//            final displacement while the top wall holds σn; leaked grains removed.
// Writes series.csv, summary.json, specimen.state, log.txt, plots and the effective
// configuration into the run directory; checkpoints as the triaxial test does.
#pragma once

#include <string>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/shear_box.hpp"

namespace sandwall {

struct WallShearOptions {
  bool progress = true;
  bool plots = true;            // run tools/plot/wall_shear.py at the end
  bool reuse_specimen = false;  // (resume) start from the run directory's specimen.state
  bool overwrite = false;       // replace a run already in the run directory
};

// Reads every key from `config` (rejecting unknown ones), then runs unless `check_only`.
// Returns the run directory.
std::string run_wall_shear(Config& config, bool check_only, const WallShearOptions& options = {});

// Continues an interrupted run from its last checkpoint (bit-identical to a run that
// was never interrupted); without one, shears again from the saved specimen.
// `assignments`: keys of kResumeSettable set for the rest of the run, each allowed
// only where the run goes on exactly as a fresh run with it would have gone
// (otherwise an InputError saying why); config.effective.toml then records them.
std::string resume_wall_shear(Config& config, const std::string& run_dir, const WallShearOptions& options = {},
                              const std::vector<std::string>& assignments = {});

// The shear box a configuration describes, as it is before preparation (the walls
// and grains a saved state of that run is loaded into).
ShearBox wall_shear_box(Config& config);

}  // namespace sandwall
