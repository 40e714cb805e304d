// The settling loop both specimens share (the cube under six servo walls, the shear
// box under its top wall): step the World, with its servo controllers installed by
// the caller, until every servo wall's stress is within specimen.stress_tolerance of
// its target and the unbalanced force ratio is below specimen.unbalanced_force —
// checked every 100 steps (docs/engine.md "Specimen preparation").
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

// What the container contributes to the loop.
struct SettlingHooks {
  // At every check, before the criteria: the worst relative stress error of the servo
  // walls (the container may tidy up first, e.g. remove grains that left the box).
  std::function<double()> stress_error;
  std::function<double()> void_ratio;
  // The words of the stress error in messages ("top stress error").
  std::string error_name = "stress error";
  // At every check where the settling goes on (a checkpoint may be written there:
  // its resume steps on from exactly this point).
  std::function<void()> going_on;
  // Extra numbers of the progress line (e.g. the specimen height), before the rest
  // ("": none).
  std::function<std::string()> progress_extra;
};

// Steps until settled; `start` is the step the settling began at (a resumed one's
// own start), `end_after` ends it after that many steps settled or not
// (CompactionParams::compaction_steps), p.max_steps unsettled is an InputError naming
// the keys to change. Returns the steps since `start`.
std::uint64_t settle_under_servos(World& world, const CompactionParams& p, const std::string& stage,
                                  const ProgressReport& progress, std::uint64_t start,
                                  std::optional<std::uint64_t> end_after, const SettlingHooks& hooks);

}  // namespace sandwall
