#include "sandwall/scenarios/servo_settling.hpp"

#include <fmt/core.h>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/core/error.hpp"

namespace sandwall {

std::uint64_t settle_under_servos(World& world, const CompactionParams& p, const std::string& stage,
                                  const ProgressReport& progress, std::uint64_t start,
                                  std::optional<std::uint64_t> end_after, const SettlingHooks& hooks) {
  constexpr std::uint64_t kCheckEvery = 100;
  for (;;) {
    world.step();
    const std::uint64_t done = world.step_count() - start;
    if (done % kCheckEvery != 0) continue;
    const double error = hooks.stress_error();
    const double ufr = unbalanced_force_ratio(world);
    if (error < p.stress_tolerance && ufr < p.unbalanced_force) break;
    if (end_after && done >= *end_after) {
      if (progress) progress(stage, unsettled_end(done, hooks.void_ratio(), error, ufr));
      break;
    }
    if (done >= p.max_steps)
      throw InputError(
          fmt::format("{}: not settled after {} steps (void ratio {:.4f}, {} {:.3f}, unbalanced force "
                      "{:.4f}); raise specimen.max_steps or relax specimen.unbalanced_force / "
                      "specimen.stress_tolerance",
                      stage, done, hooks.void_ratio(), hooks.error_name, error, ufr));
    if (hooks.going_on) hooks.going_on();
    if (progress && done % (50 * kCheckEvery) == 0) {
      const std::string extra = hooks.progress_extra ? hooks.progress_extra() : std::string();
      progress(stage, fmt::format("e={:.4f}  {}{}={:.3f}  unbalanced={:.4f}  steps={}", hooks.void_ratio(),
                                  extra.empty() ? extra : extra + "  ", hooks.error_name, error, ufr, done));
    }
  }
  return world.step_count() - start;
}

}  // namespace sandwall
