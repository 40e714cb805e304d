#include "sandwall/scenarios/run_state.hpp"

#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/saved_state.hpp"

namespace sandwall {

std::string run_state_file(const std::string& run_dir, const std::string& label) {
  const RunDirectory dir = RunDirectory::existing(run_dir);
  if (label == "specimen" || label == "failure") {
    const std::string path = dir.file(label + ".state");
    if (!std::filesystem::exists(path))
      throw InputError(
          dir.path() + ": no " + label + ".state" +
          (label == "specimen" ? " (the run has not finished its preparation)" : " (the run did not fail)"));
    return path;
  }
  const std::string index_path = dir.file("snapshots/index.json");
  if (!std::filesystem::exists(index_path))
    throw InputError(dir.path() + ": no state '" + label + "' (no snapshots; 'specimen' is the prepared specimen)");
  const nlohmann::json index = read_json(index_path);
  if (!index.contains(label)) {
    std::string labels = "specimen";
    for (const auto& [l, entry] : index.items()) labels += ", " + l;
    throw InputError(dir.path() + ": no state '" + label + "'; this run has: " + labels);
  }
  return dir.file("snapshots/" + index[label].at("file").get<std::string>());
}

RunState load_run_state(const std::string& run_dir, const std::string& label) {
  const RunDirectory dir = RunDirectory::existing(run_dir);
  const std::string config_path = dir.file("config.effective.toml");
  Config config = Config::from_file(config_path);
  const std::string state = run_state_file(run_dir, label);
  RunState r;
  const LabTestKind& kind = find_lab_test(config);
  r.scenario = kind.name;
  // A state is read with the geometry of the run's configuration: it must be its own.
  std::unique_ptr<Specimen> specimen = kind.container(config);
  check_resumed_state(run_dir, "state '" + label + "'", specimen->world.load_state(state),
                      state_note(config.effective()));
  const SpecimenFrame frame = specimen->frame();
  r.lower = frame.lower;
  r.upper = frame.upper;
  r.periodic = frame.periodic;
  r.d50 = frame.d50;
  r.world = std::move(specimen->world);
  return r;
}

}  // namespace sandwall
