// The settings every test in the cube (cube_specimen.hpp) shares — the triaxial
// cell, the oedometer: its preparation (specimen_test.hpp) and the cell's walls,
// read once for all of them.
#pragma once

#include <string>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/cube_specimen.hpp"
#include "sandwall/scenarios/specimen_test.hpp"

namespace sandwall {

struct CubeTestSettings : PreparationSettings {
  WallSurface wall_surface = kSmoothCubeWalls;
};

// What a specimen loaded into a cube must share with the configuration that loads
// it: the grains and the seed that drew them, which also size the cube its walls are
// placed from (the state holds where they moved).
// (Inline here: the tests' traits, constants of other files, are made from it.)
inline const KeySelection kCubeSpecimenKeys{{"scenario", "grains.", "run.seed"}, {}};

// [run], [material], a packing or the [grains], [time]; the memory the grains need.
void read_cube_grains(Config& c, CubeTestSettings& p, const std::string& test);
// The preparation at `stress` (Pa) — [specimen], a saved specimen — the cell's walls
// (`walls`) and [checkpoint]; after read_cube_grains.
void read_cube_preparation(Config& c, CubeTestSettings& p, const std::string& test, double stress,
                           const WallSurfaceKeys& walls);

// The cell before preparation: the grains placed for their preparation, or the packing's.
CubeSpecimen make_cube(const CubeTestSettings& p);

}  // namespace sandwall
