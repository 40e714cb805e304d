#include "sandwall/scenarios/loading_stage.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>

#include "sandwall/core/interrupt.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/progress.hpp"

namespace sandwall {

LoadingResult run_loading(LabRun& run, World& world, LoadingStage& stage, CsvSeries& series,
                          const LoadingSchedule& schedule) {
  const auto start = std::chrono::steady_clock::now();
  auto last_checkpoint = start;
  const std::uint64_t resumed_at = world.step_count();
  const double final_measure = stage.final_measure();
  for (;;) {
    const double x = stage.measure();
    if (stage.record_due(x) || x >= final_measure) {
      const std::string numbers = stage.record(x);
      const double steps_per_s =
          static_cast<double>(world.step_count() - resumed_at) / std::max(seconds_since(start), 1e-9);
      const double remaining = (final_measure - x) / (stage.measure_per_step() * world.time_step());  // steps
      run.progress("shear", fmt::format("{}  {:.0f} steps/s  ETA {:.0f} s", numbers, steps_per_s,
                                        steps_per_s > 0 ? remaining / steps_per_s : 0.0));
      if (x >= final_measure) break;
    }
    stage.before_step(world.step_count() - schedule.step0);
    world.step();
    const auto now = std::chrono::steady_clock::now();
    const bool due = (world.step_count() - schedule.step0) % schedule.checkpoint_steps == 0 ||
                     std::chrono::duration<double>(now - last_checkpoint).count() > 60.0 * schedule.checkpoint_minutes;
    if (due || interrupt_signal() != 0) {
      nlohmann::json driver = stage.checkpoint_state(schedule.wall_before + seconds_since(start));
      driver["stage"] = "shear";
      write_checkpoint(run.dir, world, driver, series.bytes(), run.state_note);
      last_checkpoint = now;
      if (interrupt_signal() != 0)
        throw Interrupted(
            fmt::format("interrupted at step {} ({}); checkpoint written — continue with "
                        "`sandwall resume {}`",
                        world.step_count(), stage.describe(stage.measure()), run.dir.path()));
    }
  }
  run.progress.end_line();
  return {schedule.wall_before + seconds_since(start), world.step_count() - resumed_at, seconds_since(start)};
}

}  // namespace sandwall
