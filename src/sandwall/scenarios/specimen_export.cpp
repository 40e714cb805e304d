#include "sandwall/scenarios/specimen_export.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/io/packing_file.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/saved_state.hpp"
#include "sandwall/scenarios/scenario.hpp"
#include "sandwall/scenarios/triaxial.hpp"
#include "sandwall/scenarios/wall_shear.hpp"

namespace sandwall {
namespace {

// The file of state `label` in the run directory.
std::string state_file(const RunDirectory& dir, const std::string& label) {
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

// The World's spheres in the packing's frame: the specimen's box from `lower` to
// `upper`, periodic axes wrapped into it.
Packing packing_of(const World& w, const Vec3& lower, const Vec3& upper, const std::array<bool, 3>& periodic) {
  Packing p;
  p.lower = lower;
  p.box = upper - lower;
  for (std::size_t i = 0; i < w.particles.size(); ++i) {
    Vec3 x = w.particles.position[i];
    for (int a = 0; a < 3; ++a)
      if (periodic[a]) {
        x[a] -= p.box[a] * std::floor((x[a] - lower[a]) / p.box[a]);
        if (!(x[a] < upper[a])) x[a] = lower[a];
      }
    p.centres.push_back(x);
    p.radii.push_back(w.particles.radius[i]);
  }
  return p;
}

}  // namespace

std::string export_specimen(const std::string& run_dir, const std::string& label, const std::string& format,
                            const std::string& output) {
  if (std::find(kExportFormats.begin(), kExportFormats.end(), format) == kExportFormats.end())
    throw InputError("export: format '" + format + "' is not one of packing, yade, lammps-data");
  RunDirectory dir(run_dir);
  const std::string config_path = dir.file("config.effective.toml");
  if (!std::filesystem::exists(config_path))
    throw InputError(run_dir + ": not a run directory (no config.effective.toml)");
  Config config = Config::from_file(config_path);
  const std::string state = state_file(dir, label);
  const bool triaxial = config.choice("scenario", "wall_shear", kScenarios) == "triaxial";

  Packing packing;
  std::array<bool, 3> periodic{false, false, false};
  double density = 0.0;
  std::size_t spheres = 0;
  const auto load = [&](World& world) {
    // A state is read with the geometry of the run's configuration: it must be its own.
    check_resumed_state(run_dir, "state '" + label + "'", world.load_state(state), state_note(config.effective()));
    density = world.materials.at(0).density;
    spheres = world.particles.size();
  };
  if (triaxial) {
    CubeSpecimen cube = triaxial_cube(config);
    load(cube.world);
    packing = packing_of(cube.world, cube.lower_corner(), cube.lower_corner() + cube.size(), periodic);
  } else {
    ShearBox box = wall_shear_box(config);
    load(box.world);
    // The box's frame: x from the left wall where the box now stands, y from the
    // valley floor, z across the periodic width.
    periodic = {false, false, true};
    const Vec3 lower{box.left_edge(), 0.0, 0.0};
    packing = packing_of(box.world, lower, lower + Vec3{box.geometry.length, box.top(), box.geometry.width}, periodic);
    packing.d50 = box.geometry.d50;  // the grooves' and the box's size unit
  }

  std::string path = output;
  if (path.empty()) {
    std::filesystem::create_directories(dir.file("export"));
    const char* ext = format == "lammps-data" ? ".data" : ".txt";
    path = dir.file("export/" + label + "_" + format + ext);
  }
  const std::string comment =
      fmt::format("sandwall {} (commit {}): state '{}' of {} ({}), {} spheres, SI units", kVersion, kCommit, label,
                  std::filesystem::path(run_dir).filename().string(), triaxial ? "triaxial" : "wall shear", spheres);
  if (format == "packing")
    write_packing(path, packing);
  else if (format == "yade")
    write_yade_text(path, packing, comment);
  else
    write_lammps_data(path, packing, density, periodic, comment);
  return path;
}

}  // namespace sandwall
