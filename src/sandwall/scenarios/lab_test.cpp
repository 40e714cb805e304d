#include "sandwall/scenarios/lab_test.hpp"

#include <fmt/core.h>

#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/io/output_rank.hpp"
#include "sandwall/scenarios/saved_state.hpp"

namespace sandwall {

RunDirectory open_run_directory(const Config& config, const std::string& output, bool overwrite,
                                const std::optional<std::string>& resume_dir) {
  if (resume_dir) {
    check_effective_file(*resume_dir, read_text_file(*resume_dir + "/config.effective.toml"), config.effective());
    RunDirectory dir(*resume_dir);
    dir.lock("resume");
    return dir;
  }
  RunDirectory dir(output);
  dir.lock("run");
  const std::vector<std::string> kept = dir.start_fresh(config.effective(), overwrite);
  if (!kept.empty()) {
    std::string listed;
    for (std::size_t k = 0; k < kept.size() && k < 8; ++k) listed += (k ? ", " : "") + kept[k];
    if (kept.size() > 8) listed += fmt::format(", … ({} in all)", kept.size());
    dir.log("--overwrite kept what sandwall did not write: " + listed);
  }
  return dir;
}

LabRun::LabRun(RunDirectory dir_, const LabTestOptions& options_, double progress_interval, std::string note)
    : dir(std::move(dir_)),
      options(options_),
      progress(options_.progress, progress_interval),
      state_note(std::move(note)) {}

std::string LabRun::specimen_to_load(const std::string& specimen_load) const {
  if (!specimen_load.empty()) return specimen_load;
  if (options.reuse_specimen && std::filesystem::exists(dir.file("specimen.state"))) return dir.file("specimen.state");
  return {};
}

ProgressReport LabRun::report() {
  return [this](const std::string& stage, const std::string& text) {
    if (interrupt_signal() != 0) throw Interrupted("interrupted during " + stage);
    progress(stage, text);
  };
}

void LabRun::guarded(const World& world, const std::function<void()>& stage) {
  try {
    stage();
  } catch (const NumericalError& e) {
    // One part of a decomposed specimen holds no whole state to save.
    if (world.particles.size() > 0 && !world.exchange() && writes_run_files())
      world.save_state(dir.file("failure.state"), state_note);
    dir.log(std::string("numerical failure: ") + e.what());
    throw;
  } catch (const Interrupted& e) {
    progress.end_line();
    dir.log(e.what());
    throw;
  }
}

void LabTest::run_stage(const std::string& stage) {
  if (next_ >= kLabStages.size())
    throw InputError(fmt::format("stage '{}': the test has finished (results in {}/)", stage, lab_.dir.path()));
  if (stage != kLabStages[next_]) {
    bool known = false;
    for (const char* s : kLabStages) known = known || stage == s;
    if (!known)
      throw InputError(
          fmt::format("stage '{}': no such stage (the stages are place, compact, consolidate, shear, "
                      "summarise, in this order)",
                      stage));
    throw InputError(fmt::format("stage '{}': the next stage due is '{}' (the stages run once each, in order)", stage,
                                 kLabStages[next_]));
  }
  // Here, not when the test is opened: a host with handlers of its own (the Python
  // module) runs a stage inside an InterruptScope, which gives them back after it.
  install_interrupt_handlers();
  const World& w = world();
  switch (next_) {
    case 0:
      lab_.guarded(w, [this] { place(); });
      break;
    case 1:
      lab_.guarded(w, [this] { compact(); });
      break;
    case 2:
      lab_.guarded(w, [this] { consolidate(); });
      break;
    case 3:
      lab_.guarded(w, [this] { shear(); });
      break;
    default:
      lab_.guarded(w, [this] { summarise(); });
      break;
  }
  ++next_;
}

std::string LabTest::run() {
  while (next_ < kLabStages.size()) run_stage(kLabStages[next_]);
  return lab_.dir.path();
}

std::string LabTest::next_stage() const { return next_ < kLabStages.size() ? kLabStages[next_] : ""; }

void LabTest::resume_at(const std::string& stage) {
  for (std::size_t i = 0; i < kLabStages.size(); ++i)
    if (stage == kLabStages[i]) next_ = i;
}

}  // namespace sandwall
