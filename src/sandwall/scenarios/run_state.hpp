// A state a run wrote — its prepared specimen, its failure state or a snapshot — read
// back into a World built from that run's own configuration (the walls and materials
// it ran with), and checked to be that run's. `sandwall export` and the Python
// module's run reader both start here.
#pragma once

#include <array>
#include <string>

#include "sandwall/world/world.hpp"

namespace sandwall {

struct RunState {
  World world;
  std::string scenario;  // the run's test (lab_test_registry.hpp)
  // m, the specimen's box in the World's frame: the cube's walls; the shear box's
  // from its left wall where it now stands, the valley floor and the periodic width
  // (the layer's thickness in the 2D mode) up to its top wall.
  Vec3 lower, upper;
  std::array<bool, 3> periodic{false, false, false};
  double d50 = 0.0;  // m, the shear box's size unit; of the triaxial cube its grains' d50 by mass (summary d50_m)
};

// The file of state `label` in the run directory `run_dir`: "specimen"
// (specimen.state), "failure" (failure.state) or a label of snapshots/index.json.
// An InputError lists the labels the run has where `label` is not among them.
std::string run_state_file(const std::string& run_dir, const std::string& label);

// Reads state `label` of the run in `run_dir` (InputError when the directory is not
// a run, has no such state, or the state is not that run's).
RunState load_run_state(const std::string& run_dir, const std::string& label);

}  // namespace sandwall
