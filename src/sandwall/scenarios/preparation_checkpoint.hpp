// PreparationCheckpoints: a preparation stopped and resumed where it was — the
// paper's wall shear box prepares for hours (docs/engine.md "Specimen preparation").
// Every checkpoint.every_minutes and at a stop request the World is written with the
// phase it is in — "growth" (the grains growing in place), "compaction" (settling at
// μ_c) or "normal" (settling at the test friction and stress) —, the step that phase
// began at, the μ_c under way, the search's finished trials, the preparation's wall
// time so far, and what the test adds (its specimen's own bookkeeping). A resume
// replays the finished trials from their results, continues the trial under way from
// the checkpoint, and the search goes on as the stopped one would have: the same bits
// as a run never stopped. Both lab tests prepare through it.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/scenarios/lab_test.hpp"
#include "sandwall/scenarios/sphere_order.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

// A specimen's part in a resumable μ_c search.
struct CompactionTrials {
  std::function<void()> place_fresh;  // a fresh placement to compact next
  std::function<void()> restore;      // the checkpoint's specimen, as it was
  // Compacts the current specimen at μ_c (degrees) — from `resume` where given —
  // and returns its e0 and the World's step count.
  std::function<std::pair<double, std::uint64_t>(double friction_deg, const PreparationResume* resume)> compact;
};

class PreparationCheckpoints {
 public:
  // `lab`: the run; `every_minutes`: checkpoint.every_minutes; `checkpoint`: the
  // preparation checkpoint a resume continues from (none: a fresh preparation).
  void start(LabRun& lab, double every_minutes, std::optional<nlohmann::json> checkpoint);

  // "growth", "compaction" or "normal" where a resume continues; "" otherwise.
  std::string resumed_phase() const;
  // The resumed checkpoint's record (resumed_phase() not empty).
  const nlohmann::json& resumed() const { return *resumed_; }
  // Where a resume continues the settling at the test stress (phase "normal"): the
  // step it began at, with the test's compaction result and sphere order as the
  // checkpoint holds them. None where the resume is elsewhere (or none).
  std::optional<std::uint64_t> resumed_settling(CompactionResult& compaction, SphereOrder& order) const;
  // s of preparation wall time, in this process and the stopped ones before it.
  double wall_s() const;

  // Whether a checkpoint is due by the wall clock (checkpoint.every_minutes).
  bool due() const;
  // Writes a checkpoint of `world`, the whole specimen, and throws Interrupted after
  // it where `stop` (a stop was requested). `stage`: the phase's progress name;
  // `record`: the test's fields, stored beside the preparation's and read back by the
  // test on resume.
  void write(const World& world, const std::string& stage, std::uint64_t phase_start, const nlohmann::json& record,
             bool stop);

  // The μ_c search (compaction_search.hpp), its trials resumable. The first trial
  // compacts the specimen already placed (`first_is_placed`) or a fresh placement.
  CompactionResult search(const CompactionParams& p, const ProgressReport& report, bool first_is_placed,
                          const CompactionTrials& trials);
  // The search is over: checkpoints from here are of the settling at the test friction.
  void search_done() { searching_ = false; }

 private:
  LabRun* lab_ = nullptr;
  double every_minutes_ = 10.0;
  std::optional<nlohmann::json> resumed_;
  double wall_before_ = 0.0;  // s of preparation in the processes before a resume
  std::vector<CompactionTrial> finished_;
  bool searching_ = true;
  double friction_now_ = 0.0;  // degrees, μ_c of the compaction under way
  std::chrono::steady_clock::time_point process_start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_checkpoint_ = std::chrono::steady_clock::now();
};

}  // namespace sandwall
