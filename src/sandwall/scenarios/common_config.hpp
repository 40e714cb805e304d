// The configuration sections every scenario shares, read once here with their
// defaults (the paper's Table 1) and allowed ranges:
//   [material]  grain contact parameters and damping
//   [grains]    grain size distribution and number of grains
//   [specimen]  preparation: the compaction stress, μ_c or a target void ratio, settling
//   [time]      time step
//   [run]       output directory, threads, seed
#pragma once

#include <cstdint>
#include <string>

#include "sandwall/contact/material.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/particles/grain_size_distribution.hpp"
#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/scenarios/grain_growth.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

struct GrainSettings {
  GrainSizeDistribution distribution = GrainSizeDistribution::linear(0.25e-3, 0.75e-3);
  std::size_t count = 0;
};

struct RunSettings {
  std::string output;  // run directory
  int threads = 0;
  std::uint64_t seed = 1;
  double progress_interval = 10.0;  // s of wall time between progress lines in a log
};

// The [material] section: the grains' Material (the contact law's parameters, the
// rolling lever among them), and the local damping α_d into `world`: Table 1 lists it
// with the material, but it acts in the integrator, on each sphere's resultant
// (docs/physics.md "Damping"), so it is a World setting.
Material read_material(Config& c, WorldSettings& world);
// A test's World before its walls and grains: its settings and its one material.
void configure_world(World& w, const WorldSettings& settings, const Material& material);
// default_count 0: grains.count is optional and 0 when absent.
GrainSettings read_grains(Config& c, double default_d_min, double default_d_max, std::int64_t default_count);
// The [specimen] preparation keys, with the scenario's defaults; `stress` is the
// compaction target, `test_friction` (rad) the default μ_c without a target. Without
// `compacts` (a specimen from a packing) only the settling keys are read.
CompactionParams read_compaction(Config& c, double stress, double test_friction, const CompactionParams& defaults,
                                 bool compacts = true);
// specimen.placement, specimen.placement_solid_fraction, specimen.growth_steps.
// `shear_box`: the growth keys of the shear box's top wall (`specimen.growth_top_wall`,
// `specimen.growth_void_ratio`) are read; elsewhere they are refused. `defaults`: the
// values a key takes when it is absent.
PlacementSettings read_placement(Config& c, bool shear_box, const PlacementSettings& defaults = {});
// A wall's surface from `<prefix>friction_deg`, `<prefix>rolling` and
// `<prefix>stiffness` ("facet", the default: the wall as a sphere of 2R, K_n =
// 4/3·E_c·R, YADE's facets; "box": of R, K_n = E_c·R, YADE's Box bodies;
// "half_space": K_n = 2·E_c·R); `what` names the wall in messages.
WallSurface read_wall_surface(Config& c, const std::string& prefix, double friction_deg, bool rolling,
                              const std::string& what);
void read_time(Config& c, WorldSettings& s);
RunSettings read_run(Config& c, const std::string& default_output);

}  // namespace sandwall
