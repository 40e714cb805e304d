#include "sandwall/scenarios/preparation_checkpoint.hpp"

#include <fmt/core.h>

#include "sandwall/core/interrupt.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/progress.hpp"

namespace sandwall {

void PreparationCheckpoints::start(LabRun& lab, double every_minutes, std::optional<nlohmann::json> checkpoint) {
  lab_ = &lab;
  every_minutes_ = every_minutes;
  resumed_ = std::move(checkpoint);
  process_start_ = last_checkpoint_ = std::chrono::steady_clock::now();
  if (resumed_) {
    wall_before_ = resumed_->at("preparation_wall_s").get<double>();
    finished_ = resumed_->at("trials").get<std::vector<CompactionTrial>>();
    searching_ = resumed_phase() != "normal";
  }
}

std::string PreparationCheckpoints::resumed_phase() const {
  return resumed_ ? resumed_->at("phase").get<std::string>() : std::string();
}

std::optional<std::uint64_t> PreparationCheckpoints::resumed_settling(CompactionResult& compaction,
                                                                      SphereOrder& order) const {
  if (resumed_phase() != "normal") return std::nullopt;
  compaction = resumed_->at("compaction").get<CompactionResult>();
  order = resumed_->at("order").get<SphereOrder>();
  return resumed_->at("phase_start").get<std::uint64_t>();
}

double PreparationCheckpoints::wall_s() const { return wall_before_ + seconds_since(process_start_); }

bool PreparationCheckpoints::due() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >=
         60.0 * every_minutes_;
}

void PreparationCheckpoints::write(const World& world, const std::string& stage, std::uint64_t phase_start,
                                   const nlohmann::json& record, bool stop) {
  const auto now = std::chrono::steady_clock::now();
  nlohmann::json driver = record;
  driver.update({{"stage", "preparation"},
                 {"phase", stage == "growth" ? "growth"
                           : searching_      ? "compaction"
                                             : "normal"},
                 {"phase_start", phase_start},
                 {"friction_deg", friction_now_},
                 {"trials", finished_},
                 {"preparation_wall_s", wall_s()}});
  write_checkpoint(lab_->dir, world, driver, {}, lab_->state_note);
  last_checkpoint_ = now;
  if (stop)
    throw Interrupted(fmt::format(
        "interrupted during the preparation ({}, step {}); checkpoint written — continue with `sandwall resume {}`",
        stage, world.step_count(), lab_->dir.path()));
}

CompactionResult PreparationCheckpoints::search(const CompactionParams& p, const ProgressReport& report,
                                                bool first_is_placed, const CompactionTrials& trials) {
  const std::string phase = resumed_phase();
  bool continued = false;  // the trial under way in the checkpoint
  bool placed = first_is_placed;
  return search_compaction_friction(
      p,
      [&](double friction_deg) {
        // A trial the stopped run finished: its result, as the search had it.
        for (const CompactionTrial& t : finished_)
          if (t.friction_deg == friction_deg) return std::make_pair(t.void_ratio, t.steps);
        friction_now_ = friction_deg;
        std::pair<double, std::uint64_t> result;
        if (resumed_ && phase != "normal" && !continued && friction_deg == resumed_->at("friction_deg").get<double>()) {
          trials.restore();
          continued = true;
          const auto phase_start = resumed_->at("phase_start").get<std::uint64_t>();
          // A checkpoint without the growth's own count is of a growth that never waited.
          const PreparationResume at{
              phase, phase_start,
              resumed_->value("growth_progress", resumed_->at("step").get<std::uint64_t>() - phase_start),
              resumed_->value("growth_paused", std::uint64_t{0}), resumed_->value("growth_waiting", false)};
          lab_->dir.log(fmt::format("resumed the preparation ({}, μ_c = {:.3f}°) at step {}", phase, friction_deg,
                                    resumed_->at("step").get<std::uint64_t>()));
          result = trials.compact(friction_deg, &at);
        } else {
          if (!placed) trials.place_fresh();
          placed = false;
          result = trials.compact(friction_deg, nullptr);
        }
        finished_.push_back({friction_deg, result.first, result.second});
        return result;
      },
      report);
}

}  // namespace sandwall
