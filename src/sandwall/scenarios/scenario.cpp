#include "sandwall/scenarios/scenario.hpp"

#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/scenarios/triaxial.hpp"
#include "sandwall/scenarios/wall_shear.hpp"

namespace sandwall {

namespace {

std::string scenario_name(Config& config) {
  if (!config.has("scenario"))
    config.fail("scenario", "missing: say which test this file runs, e.g. scenario = \"wall_shear\"");
  return config.choice("scenario", "wall_shear", kScenarios);
}

}  // namespace

std::unique_ptr<LabTest> open_lab_test(Config& config, const LabTestOptions& options) {
  if (scenario_name(config) == "triaxial") return std::make_unique<TriaxialTest>(config, options);
  return std::make_unique<WallShearTest>(config, options);
}

std::string run_scenario(Config& config, bool check_only, bool progress, bool plots, bool overwrite,
                         const Communicator* ranks) {
  const std::string name = scenario_name(config);
  if (name == "triaxial") return run_triaxial(config, check_only, {progress, plots, false, overwrite, ranks});
  return run_wall_shear(config, check_only, {progress, plots, false, overwrite, ranks});
}

std::string resume_scenario(const std::string& run_dir, bool progress, bool plots, int threads,
                            const std::vector<std::string>& assignments, const Communicator* ranks) {
  const std::string config_path = run_dir + "/config.effective.toml";
  if (!std::filesystem::exists(config_path))
    throw InputError(run_dir + ": not a run directory (no config.effective.toml)");
  if (std::filesystem::exists(run_dir + "/summary.json") &&
      !std::filesystem::exists(run_dir + "/checkpoint/driver.json"))
    throw InputError(run_dir + ": this run has finished (summary.json exists); nothing to resume");
  Config config = Config::from_file(config_path);
  config.set_text("run.output", run_dir);
  if (threads >= 0) config.set("run.threads=" + std::to_string(threads));
  const std::string name = config.choice("scenario", "wall_shear", kScenarios);
  if (name == "triaxial") {
    if (!assignments.empty())
      throw InputError(
          "resume --set: a triaxial test resumes as it was configured (the cap specimen.compaction_steps may be "
          "set on a wall shear test's resume, whose settling at μ_c runs for hours at the paper's size)");
    return resume_triaxial(config, run_dir, {progress, plots, true, false, ranks});
  }
  return resume_wall_shear(config, run_dir, {progress, plots, true, false, ranks}, assignments);
}

}  // namespace sandwall
