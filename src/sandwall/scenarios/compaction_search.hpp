// The search for the compaction friction μ_c that gives a target void ratio
// (docs/engine.md "Specimen preparation"): the settled void ratio e0 rises with μ_c, so μ_c is searched in
// [0°, 89°] by regula falsi with the Illinois correction on e0(μ_c) − target. Each
// trial compacts a fresh specimen; the container (cube, shear box) is the caller's.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/contact/material.hpp"

namespace sandwall {

struct CompactionParams {
  double stress = 200e3;                    // Pa, target
  std::optional<double> target_void_ratio;  // -, absent: compact once with `friction`
  double void_ratio_tolerance = 0.005;      // -
  double friction = from_degrees(18.0);     // rad, μ_c when there is no target
  double unbalanced_force = 0.01;           // -, settled below this…
  double stress_tolerance = 0.01;           // -, …with every servo wall within this of the target
  double wall_max_speed = 0.2;              // m/s
  double servo_gain = 0.2;                  // -
  std::uint64_t max_steps = 3'000'000;      // per compaction
  // The settling at μ_c ends after this many steps (from the end of the growth) even
  // where the unbalanced force is still above the criterion; the settling at the test
  // friction that ends the preparation must still meet it. Absent: it must settle.
  // Frictionless grains in a tall box creep towards their densest state for 10^5 steps
  // and more with the unbalanced force ratio on a plateau above 0.01 (docs/engine.md
  // "Specimen preparation"): a cap is the setting that bounds such a preparation.
  std::optional<std::uint64_t> compaction_steps;
  // -, α_d while the grains grow and settle at μ_c (absent: the material's): heavier
  // damping settles sooner. The test's own α_d returns for the settling at the
  // test friction that ends the preparation, so the test starts from its own state.
  std::optional<double> local_damping;
  int max_iterations = 12;  // of the μ_c search
};

struct CompactionTrial {
  double friction_deg;
  double void_ratio;
  std::uint64_t steps;
};

struct CompactionResult {
  double void_ratio = 0.0;    // e0 of the settled specimen
  double friction_deg = 0.0;  // the μ_c that produced it
  int iterations = 0;         // compactions run
  std::vector<CompactionTrial> trials;
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CompactionTrial, friction_deg, void_ratio, steps)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(CompactionResult, void_ratio, friction_deg, iterations, trials)

// Where a stopped compaction continues (preparation_checkpoint.hpp): the phase
// ("growth", or the settling that follows it) and the World step that phase began at;
// in the growth, its steps done, those it waited and whether it waits (GrainGrowth).
struct PreparationResume {
  std::string phase;
  std::uint64_t phase_start = 0;
  std::uint64_t growth_progress = 0;
  std::uint64_t growth_paused = 0;
  bool growth_waiting = false;
};

// Progress of a long stage: (stage name, a line of numbers).
using ProgressReport = std::function<void(const std::string&, const std::string&)>;

// The progress line of a settling at μ_c ended by CompactionParams::compaction_steps
// before it met the criterion: the numbers the user needs to judge the specimen.
std::string unsettled_end(std::uint64_t steps, double void_ratio, double stress_error, double unbalanced);

// The run log's line for a finished compaction (`steps`: the World's, `seconds` its
// wall time, `unbalanced` the ratio it ended with).
std::string compaction_log_line(const CompactionResult& r, const CompactionParams& p, std::uint64_t steps,
                                double seconds, double unbalanced);

// `compact_fresh(μ_c in degrees)` compacts a new specimen, keeps it as the current
// one and returns (e0, steps). The accepted specimen is always the one compacted
// last. An unreachable target is an InputError naming the range of e0 reached.
CompactionResult search_compaction_friction(
    const CompactionParams& p, const std::function<std::pair<double, std::uint64_t>(double)>& compact_fresh,
    const ProgressReport& progress);

}  // namespace sandwall
