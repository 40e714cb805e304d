#include "sandwall/scenarios/run_state.hpp"

#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/particles/grain_size_distribution.hpp"
#include "sandwall/scenarios/saved_state.hpp"
#include "sandwall/scenarios/scenario.hpp"
#include "sandwall/scenarios/triaxial.hpp"
#include "sandwall/scenarios/wall_shear.hpp"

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
  r.scenario = config.choice("scenario", "wall_shear", kScenarios);
  // A state is read with the geometry of the run's configuration: it must be its own.
  const auto load = [&](World& world) {
    check_resumed_state(run_dir, "state '" + label + "'", world.load_state(state), state_note(config.effective()));
  };
  if (r.scenario == "triaxial") {
    CubeSpecimen cube = triaxial_cube(config);
    load(cube.world);
    r.lower = cube.lower_corner();
    r.upper = r.lower + cube.size();
    std::vector<double> diameters;
    for (double radius : cube.world.particles.radius) diameters.push_back(2.0 * radius);
    r.d50 = summarize(diameters).d50;  // by mass, as the summary's d50_m
    r.world = std::move(cube.world);
  } else {
    ShearBox box = wall_shear_box(config);
    load(box.world);
    r.periodic = {false, false, !box.geometry.planar};  // a 2D layer has no images along z
    r.lower = {box.left_edge(), 0.0, 0.0};
    r.upper = r.lower + Vec3{box.geometry.length, box.top(), box.geometry.width};
    r.d50 = box.geometry.d50;
    r.world = std::move(box.world);
  }
  return r;
}

}  // namespace sandwall
