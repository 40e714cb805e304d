// The skeleton every lab test is composed of (docs/engine.md "Lab-test stages"): one
// specimen taken through named stages, in this order —
//   place        the grains placed, or a packing or a saved specimen loaded;
//   compact      servo compaction with the compaction friction μ_c (searched for a
//                target e0); nothing for a loaded specimen or a packing;
//   consolidate  the test friction, settled again at the test stress; the specimen
//                is saved here (specimen.state);
//   shear        the loading of the test (the triaxial compression, the wall shear)
//                in the one record/progress/checkpoint loop of loading_stage.hpp;
//   summarise    summary.json, the plots, the run's last log line.
// A test runs them all (`run`), or a caller runs them one at a time (the Python
// module), looking at and changing the specimen between them. A resumed run continues
// the stage its checkpoint was written in; the stages before it count as done.
// What all stages of a run share is a LabRun: its directory, progress, the stop
// request, the note stored with every state, and the error ladder.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>

#include "sandwall/io/config.hpp"
#include "sandwall/io/progress.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

class Communicator;

struct LabTestOptions {
  bool progress = true;
  bool plots = true;            // run the test's tools/plot/ script at the end
  bool reuse_specimen = false;  // (resume) start from the run directory's specimen.state
  bool overwrite = false;       // replace a run already in the run directory
  // The MPI ranks the test's loading is decomposed over (loading_stage.hpp); none:
  // one process. Every rank prepares the whole specimen alike; rank 0 writes.
  const Communicator* ranks = nullptr;
};

// The stages, in the order a test runs them.
inline constexpr std::array<const char*, 5> kLabStages{"place", "compact", "consolidate", "shear", "summarise"};

// Opens the run directory of `config` (run.output) for a fresh run — locked, refused
// when it holds a run unless `overwrite`, the effective configuration written — or
// `resume_dir` for a resume: locked, its config.effective.toml checked to be the
// record of `config`.
RunDirectory open_run_directory(const Config& config, const std::string& output, bool overwrite,
                                const std::optional<std::string>& resume_dir);

class LabRun {
 public:
  LabRun(RunDirectory dir, const LabTestOptions& options, double progress_interval, std::string state_note);

  RunDirectory dir;
  LabTestOptions options;
  Progress progress;
  std::string state_note;  // stored with every state the run writes (saved_state.hpp)

  // The saved specimen a test starts from instead of preparing one: `specimen_load`
  // (the key specimen.load) if set, else — resuming a run stopped after its
  // preparation — the run directory's own specimen.state, else none ("").
  std::string specimen_to_load(const std::string& specimen_load) const;

  // The report of a long stage: its progress line, and Interrupted at a stop request.
  ProgressReport report();

  // Runs `stage` with the error ladder every stage has: a NumericalError saves the
  // failing World (`failure.state`, for inspection: resuming would fail again) and
  // logs it; an Interrupted ends the progress line and logs its message. Both rethrow.
  void guarded(const World& world, const std::function<void()>& stage);
};

// A lab test as its stages (kLabStages). Each stage runs once, in order; a stage
// asked for out of order is an InputError naming the one due.
class LabTest {
 public:
  virtual ~LabTest() = default;
  LabTest(const LabTest&) = delete;  // the stages keep references into the test
  LabTest& operator=(const LabTest&) = delete;

  // Runs the stage named `stage`, which must be the next one due.
  void run_stage(const std::string& stage);
  // Runs every stage still due; returns the run directory.
  std::string run();
  // The next stage due, or "" when the test has finished.
  std::string next_stage() const;
  const std::string& run_directory() const { return lab_.dir.path(); }
  // Whether the test shows its progress (LabTestOptions::progress).
  bool shows_progress() const { return lab_.options.progress; }
  // Its run directory, for a loading of the user's own in it (own_loading.hpp), and
  // the note every state of the run carries (LabRun::state_note).
  const RunDirectory& directory() const { return lab_.dir; }
  const std::string& state_note() const { return lab_.state_note; }
  // Gives the run directory's lock up: the test writes nothing more (a loading of the
  // user's own closed from Python, so that the same process may open the directory again).
  void close_directory() { lab_.dir.unlock(); }

  // The specimen's World (the same object through all stages; its arrays are
  // replaced where a stage places a fresh specimen).
  virtual World& world() = 0;

 protected:
  explicit LabTest(LabRun lab) : lab_(std::move(lab)) {}

  virtual void place() = 0;
  virtual void compact() = 0;
  virtual void consolidate() = 0;
  virtual void shear() = 0;
  virtual void summarise() = 0;

  // A resumed run: the stages before `stage` count as done.
  void resume_at(const std::string& stage);

  LabRun lab_;

 private:
  std::size_t next_ = 0;  // index into kLabStages
};

}  // namespace sandwall
