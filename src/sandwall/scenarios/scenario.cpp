#include "sandwall/scenarios/scenario.hpp"

#include "sandwall/scenarios/triaxial.hpp"

namespace sandwall {

std::string run_scenario(Config& config, bool check_only, bool progress, bool plots) {
  if (!config.has("scenario"))
    config.fail("scenario", "missing: say which test this file runs, e.g. scenario = \"triaxial\"");
  const std::string name = config.choice("scenario", "triaxial", kScenarios);
  TriaxialOptions options;
  options.progress = progress;
  options.plots = plots;
  return run_triaxial(config, check_only, options);
}

std::string resume_scenario(const std::string& run_dir, bool progress, bool plots) {
  TriaxialOptions options;
  options.progress = progress;
  options.plots = plots;
  return resume_triaxial(run_dir, options);
}

}  // namespace sandwall
