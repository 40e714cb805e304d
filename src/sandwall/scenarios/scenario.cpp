#include "sandwall/scenarios/scenario.hpp"

#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"

namespace sandwall {

std::unique_ptr<LabTest> open_lab_test(Config& config, const LabTestOptions& options) {
  LabTestOptions fresh = options;
  fresh.reuse_specimen = false;
  return find_lab_test(config).open(config, fresh, {}, {});
}

std::string run_scenario(Config& config, bool check_only, bool progress, bool plots, bool overwrite,
                         const Communicator* ranks) {
  const LabTestKind& kind = find_lab_test(config);
  if (check_only) return kind.check(config);
  return kind.open(config, {progress, plots, false, overwrite, ranks}, {}, {})->run();
}

std::string resume_scenario(const std::string& run_dir, bool progress, bool plots, int threads,
                            const std::vector<std::string>& assignments, const Communicator* ranks) {
  const std::string config_path = run_dir + "/config.effective.toml";
  if (!std::filesystem::exists(config_path))
    throw InputError(run_dir + ": not a run directory (no config.effective.toml)");
  // A loading written in Python is continued by its script (own_loading.hpp): a resume
  // here would run the test's own loading over its series.
  if (std::filesystem::exists(run_dir + "/own_test.json")) {
    const nlohmann::json own = read_json(run_dir + "/own_test.json");
    throw InputError(run_dir + ": a test of your own ('" + own.value("own_test", std::string("?")) +
                     "', a loading written in Python on the " + own.value("test", std::string("?")) +
                     " test's specimen); run its script again to continue it (docs/python.md \"Your own test\")");
  }
  if (std::filesystem::exists(run_dir + "/summary.json") &&
      !std::filesystem::exists(run_dir + "/checkpoint/driver.json"))
    throw InputError(run_dir + ": this run has finished (summary.json exists); nothing to resume");
  Config config = Config::from_file(config_path);
  config.set_text("run.output", run_dir);
  if (threads >= 0) config.set("run.threads=" + std::to_string(threads));
  if (!config.has("scenario"))
    throw InputError(config_path + " is not the effective configuration of a run (it names no scenario)");
  // Without a checkpoint the run loads again the specimen it saved.
  return find_lab_test(config).open(config, {progress, plots, true, false, ranks}, run_dir, assignments)->run();
}

}  // namespace sandwall
