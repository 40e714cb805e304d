#include "sandwall/scenarios/loading_stage.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <utility>

#include "sandwall/core/interrupt.hpp"
#include "sandwall/distributed/parted_world.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/progress.hpp"

namespace sandwall {

#if SANDWALL_HAVE_MPI
namespace {

// The loop over MPI ranks. `world` holds this rank's part while the loop runs — all
// the stage reads between records, the walls and the clock, is the same on every
// part — and the whole specimen, put together, whenever the stage reads or changes
// spheres; after the loop, the whole again.
LoadingResult run_loading_on_ranks(LabRun& run, World& world, LoadingStage& stage, CsvSeries& series,
                                   const LoadingSchedule& schedule, const Communicator& ranks) {
  // Every rank has read what it resumes from before the writer writes again.
  ranks.barrier();
  const auto start = std::chrono::steady_clock::now();
  auto last_checkpoint = start;
  const std::uint64_t resumed_at = world.step_count();
  PartedWorld parts(world, ranks);  // `world`: this rank's part
  // The balance of the ranks' measured work, in the log at most every 10,000 steps.
  std::uint64_t balance_logged_at = world.step_count();
  const auto log_balance = [&] {
    if (world.step_count() < balance_logged_at + 10'000) return;
    const std::vector<double> work = parts.exchange().work_by_rank();
    double most = 0.0, total = 0.0;
    std::string each;
    for (double w : work) {
      most = std::max(most, w);
      total += w;
      each += fmt::format("{}{:.1f}", each.empty() ? "" : " / ", w);
    }
    run.dir.log(
        fmt::format("step {}: the ranks' work since the last cut {} s (most/mean {:.3f}); slabs cut again by it",
                    world.step_count(), each, most * static_cast<double>(work.size()) / std::max(total, 1e-30)));
    balance_logged_at = world.step_count();
  };
  for (;;) {
    const double x = stage.measure();
    // A specimen that has not stepped (a packing tested as it is) has no forces yet:
    // its first record is that of its first step.
    if (world.step_count() > 0 && (stage.record_due(x) || stage.finished(x))) {
      // The record reads the parts (analysis/balance.hpp); the whole is put together
      // only for a snapshot or frame.
      std::optional<World> whole;
      const std::string numbers = stage.record(x, [&]() -> const World& {
        if (!whole) whole = parts.whole();
        return *whole;
      });
      const double steps_per_s =
          static_cast<double>(world.step_count() - resumed_at) / std::max(seconds_since(start), 1e-9);
      const double remaining = (stage.final_measure() - x) / (stage.measure_per_step() * world.time_step());  // steps
      run.progress("shear", fmt::format("{}  {:.0f} steps/s  ETA {:.0f} s  ({} ranks)", numbers, steps_per_s,
                                        steps_per_s > 0 ? remaining / steps_per_s : 0.0, ranks.size()));
      if (stage.finished(x)) break;
    }
    const std::uint64_t stage_steps = world.step_count() - schedule.step0;
    if (ranks.any(stage.upkeep_due(world, stage_steps))) {
      log_balance();  // the work since the last cut, which the next one balances
      parts.on_whole(true, [&] { stage.before_step(stage_steps); });
    }
    world.step();
    const auto now = std::chrono::steady_clock::now();
    // The ranks agree (one reduction a step): a checkpoint puts the whole specimen
    // together on all of them.
    const bool late = std::chrono::duration<double>(now - last_checkpoint).count() > 60.0 * schedule.checkpoint_minutes;
    bool stop = false, due = (world.step_count() - schedule.step0) % schedule.checkpoint_steps == 0;
    if (ranks.any(late || interrupt_signal() != 0)) {
      stop = ranks.any(interrupt_signal() != 0);
      due = true;
    }
    if (due || stop) {
      parts.on_whole(false, [&] {
        nlohmann::json driver = stage.checkpoint_state(schedule.wall_before + seconds_since(start));
        driver["stage"] = "shear";
        write_checkpoint(run.dir, world, driver, series.mark(), run.state_note);
      });
      ranks.barrier();  // written, before a stop ends the ranks
      last_checkpoint = now;
      if (stop)
        throw Interrupted(
            fmt::format("interrupted at step {} ({}); checkpoint written — continue with "
                        "`mpirun -np R sandwall resume {}` (any R, or one process)",
                        world.step_count(), stage.describe(stage.measure()), run.dir.path()));
    }
  }
  run.progress.end_line();
  parts.unite();
  return {schedule.wall_before + seconds_since(start), world.step_count() - resumed_at, seconds_since(start)};
}

}  // namespace
#endif  // SANDWALL_HAVE_MPI

LoadingResult run_loading(LabRun& run, World& world, LoadingStage& stage, CsvSeries& series,
                          const LoadingSchedule& schedule) {
#if SANDWALL_HAVE_MPI
  if (run.options.ranks && run.options.ranks->size() > 1)
    return run_loading_on_ranks(run, world, stage, series, schedule, *run.options.ranks);
#endif
  const auto start = std::chrono::steady_clock::now();
  auto last_checkpoint = start;
  const std::uint64_t resumed_at = world.step_count();
  for (;;) {
    const double x = stage.measure();
    // A specimen that has not stepped (a packing tested as it is) has no forces yet:
    // its first record is that of its first step.
    if (world.step_count() > 0 && (stage.record_due(x) || stage.finished(x))) {
      const std::string numbers = stage.record(x, [&]() -> const World& { return world; });
      const double steps_per_s =
          static_cast<double>(world.step_count() - resumed_at) / std::max(seconds_since(start), 1e-9);
      const double remaining = (stage.final_measure() - x) / (stage.measure_per_step() * world.time_step());  // steps
      run.progress("shear", fmt::format("{}  {:.0f} steps/s  ETA {:.0f} s", numbers, steps_per_s,
                                        steps_per_s > 0 ? remaining / steps_per_s : 0.0));
      if (stage.finished(x)) break;
    }
    stage.before_step(world.step_count() - schedule.step0);
    world.step();
    const auto now = std::chrono::steady_clock::now();
    const bool due = (world.step_count() - schedule.step0) % schedule.checkpoint_steps == 0 ||
                     std::chrono::duration<double>(now - last_checkpoint).count() > 60.0 * schedule.checkpoint_minutes;
    if (due || interrupt_signal() != 0) {
      nlohmann::json driver = stage.checkpoint_state(schedule.wall_before + seconds_since(start));
      driver["stage"] = "shear";
      write_checkpoint(run.dir, world, driver, series.mark(), run.state_note);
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
