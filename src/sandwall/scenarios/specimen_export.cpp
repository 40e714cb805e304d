#include "sandwall/scenarios/specimen_export.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/io/packing_file.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/run_state.hpp"

namespace sandwall {
namespace {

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
  const RunState state = load_run_state(run_dir, label);
  const bool triaxial = state.scenario == "triaxial";
  Packing packing = packing_of(state.world, state.lower, state.upper, state.periodic);
  if (!triaxial) packing.d50 = state.d50;  // the grooves' and the box's size unit
  const double density = state.world.materials.at(0).density;
  const std::size_t spheres = state.world.particles.size();

  std::string path = output;
  if (path.empty()) {
    const RunDirectory dir = RunDirectory::existing(run_dir);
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
    write_lammps_data(path, packing, density, state.periodic, comment);
  return path;
}

}  // namespace sandwall
