// SpecimenTest: a lab test (lab_test.hpp) whose specimen is prepared in a container
// (specimen.hpp) — every test of this project. Its first three stages are written
// here once, over the container's interface:
//   place        a saved specimen loaded (specimen.load, or the run's own
//                specimen.state on a resume), or a packing, or the grains placed
//                fresh in the container;
//   compact      the μ_c search (compaction_search.hpp): each trial a fresh placement
//                grown and settled under the servo walls; nothing for a loaded
//                specimen or a packing;
//   consolidate  the test friction, settled again at the test stress (a packing:
//                where it asks to be); the specimen saved with its record
//                (specimen.state, specimen.state.json).
// The preparation is checkpointed (preparation_checkpoint.hpp) and a resume goes on
// where it stopped; so is the test's loading (loading_stage.hpp), whose checkpoint a
// resume hands to the test. A test brings its container, its loading ("shear") and
// its summary (docs/engine.md "Lab-test stages").
#pragma once

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/scenarios/lab_test.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/packing_specimen.hpp"
#include "sandwall/scenarios/preparation_checkpoint.hpp"
#include "sandwall/scenarios/saved_state.hpp"
#include "sandwall/scenarios/specimen.hpp"
#include "sandwall/scenarios/sphere_order.hpp"

namespace sandwall {

// What every specimen test reads for its preparation (a test's settings derive from it).
struct PreparationSettings {
  RunSettings run;
  Material material;
  GrainSettings grains;
  WorldSettings world;
  CompactionParams compaction;
  PlacementSettings placement;
  std::optional<PackingSpecimen> packing;  // a packing to start from (skips compaction)
  std::string specimen_file;               // a saved specimen to start from (skips preparation)
  std::uint64_t checkpoint_steps = CheckpointSettings{}.every_steps;  // loading steps between checkpoints
  double checkpoint_minutes = CheckpointSettings{}.every_minutes;     // wall-clock minutes between checkpoints
  std::string state_note;                                             // stored with every state (saved_state.hpp)
  // The note the checkpoint a resume continues from carries: state_note, unless the
  // resume set a key (kResumeSettable), which the states written from then on record.
  std::string resumed_note;

  // m, the size unit of the test: the distribution's nominal d50, or a packing's.
  double d50() const { return packing ? packing->d50 : grains.distribution.nominal_d50(); }
};

// What the preparation leaves the test (its loading checkpoint carries it on).
struct PreparedSpecimen {
  CompactionResult compaction;
  SphereOrder order;                 // the spheres' spatial order, kept while loading
  std::int64_t leaked = 0;           // grains that left the container while it was prepared
  bool from_saved_specimen = false;  // a specimen prepared by another run (specimen.load)
  double wall_s = 0.0;               // s of wall time the preparation took (a loaded one's own)
};

// Checkpoints carry it as JSON (fields missing from an older one keep their defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PreparedSpecimen, compaction, order, leaked, from_saved_specimen,
                                                wall_s)

// How a test's preparation differs from another's: the names in its log and what a
// specimen it loads must share with its configuration.
struct PreparationTraits {
  std::string stress;    // the symbol of the test stress ("σn")
  std::string settling;  // the progress name of the settling at the test friction ("normal load")
  KeySelection specimen_keys;
  // Whether a loaded specimen must carry its record (specimen.state.json): where the
  // container's state needs it (the shear box's solid volume and leaks).
  bool record_required = false;
};

// A run opened for a test: its LabRun, and a resume's checkpoint, of the preparation
// or of the loading.
struct OpenedRun {
  LabRun lab;
  std::optional<nlohmann::json> preparation_checkpoint;
  std::optional<nlohmann::json> loading_checkpoint;
};

// Opens the run directory of a fresh run, or `resume_dir` with its checkpoint; a
// packing's fit in the container (`check_packing`) is refused before the directory
// is touched. `assignments`: keys of kResumeSettable a resume sets for the rest of
// the run, each allowed only where the run goes on as a fresh run with it would have
// (else an InputError saying why); `reread` reads the test's settings again with them.
OpenedRun open_specimen_run(Config& config, PreparationSettings& settings, const LabTestOptions& options,
                            const std::optional<std::string>& resume_dir, const std::vector<std::string>& assignments,
                            const std::function<void()>& reread, const std::function<void()>& check_packing);

// What opens a test: its configuration (every key read from it), its options, and for
// a resume the run directory and the keys the resume sets (kResumeSettable).
struct TestRequest {
  Config& config;
  const LabTestOptions& options;
  const std::optional<std::string>& resume_dir;
  const std::vector<std::string>& assignments;
};

// `check`: every key validated as a run would, a packing's fit and a saved specimen
// verified too (checksums, grains, box); the run directory named.
std::string check_specimen_settings(Config& config, const PreparationSettings& settings,
                                    const PreparationTraits& traits, const std::function<void()>& check_packing);

// The registry entry of a SpecimenTest `Test` (constructed from a TestRequest): `read`
// reads its settings from a configuration, `container` builds its container from them;
// `keys` declares its own keys, `series_table` documents its series.csv columns,
// `plot_script` draws a run (lab_test_registry.hpp).
template <class Test, class Read, class Container>
LabTestKind specimen_test_kind(std::string name, Read read, Container container, PreparationTraits traits,
                               std::vector<const ConfigKey*> (*keys)(), std::string series_table,
                               std::string plot_script) {
  LabTestKind kind;
  kind.name = std::move(name);
  kind.keys = keys;
  kind.series_table = std::move(series_table);
  kind.plot_script = std::move(plot_script);
  kind.open = [](Config& config, const LabTestOptions& options, const std::optional<std::string>& resume_dir,
                 const std::vector<std::string>& assignments) -> std::unique_ptr<LabTest> {
    return std::make_unique<Test>(TestRequest{config, options, resume_dir, assignments});
  };
  kind.check = [read, container, traits](Config& config) {
    const auto settings = read(config);
    return check_specimen_settings(config, settings, traits, [&] { container(settings); });
  };
  kind.container = [read, container](Config& config) -> std::unique_ptr<Specimen> {
    return std::make_unique<decltype(container(read(config)))>(container(read(config)));
  };
  return kind;
}

class SpecimenTest : public LabTest {
 protected:
  // `settings` and `specimen` are the test's own, which outlive this base; the run is
  // opened by open_specimen_run (`reread`, `check_packing` as there).
  SpecimenTest(const TestRequest& request, PreparationSettings& settings, Specimen& specimen, PreparationTraits traits,
               const std::function<void()>& reread, const std::function<void()>& check_packing);

  // A fresh container as the configuration describes it: the grains placed for their
  // preparation, or the packing's.
  virtual void place_fresh() = 0;
  // The log's line of a fresh preparation, of a packing loaded (after place_fresh).
  virtual std::string placing_line() const = 0;
  virtual std::string packing_line() const = 0;

  void place() final;
  void compact() final;
  void consolidate() final;

  // The loading's checkpoint of a resume (none: the loading starts afresh).
  const std::optional<nlohmann::json>& loading_checkpoint() const { return loading_checkpoint_; }
  // A resume of the loading: `state` read from its checkpoint, the container restored
  // (after place_fresh()), `series` continued from where the checkpoint saw it
  // (`header`: the test's columns). False where the loading starts afresh.
  template <class State>
  bool resume_loading(State& state, std::optional<CsvSeries>& series, const std::string& header) {
    if (!loading_checkpoint_) return false;
    state = loading_checkpoint_->get<State>();
    restore_loading();
    series.emplace(resume_series(lab_.dir.file("series.csv"), *loading_checkpoint_, header));
    return true;
  }
  const PreparedSpecimen& prepared() const { return prepared_; }

  // The summary's fields every test has: the test, the build, the grains, the time
  // step, the steps and wall times of the preparation and the loading, the state's hash.
  nlohmann::json common_summary(const std::string& scenario, std::uint64_t loading_step0, double preparation_wall_s,
                                double loading_wall_s, std::int64_t sorts) const;
  // The end of a run: its checkpoint removed, summary.json written, its pictures
  // drawn by `plot_script` (tools/plot/) where the options ask for them.
  void write_summary(const nlohmann::json& summary, const std::string& plot_script);

 private:
  PreparationSettings& settings_;
  Specimen& specimen_;
  PreparationTraits traits_;
  PreparationCheckpoints checkpoints_;
  std::optional<nlohmann::json> loading_checkpoint_;
  PreparedSpecimen prepared_;
  bool loaded_ = false;  // a saved specimen: prepared already
  bool placed_ = false;  // the container is a fresh placement, not compacted yet
  double compacted_s_ = 0.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();

  SpecimenTest(OpenedRun run, PreparationSettings& settings, Specimen& specimen, PreparationTraits traits);
  void fresh_container();
  void restore_preparation();
  void restore_loading();
  void save_specimen();
};

// A test as it runs: its data — `Data::p`, its settings, read by `read`; its container,
// `Data::container()`; what its loading keeps — constructed before `Interface` (a
// SpecimenTest), which refers to them; `make` builds the container from the settings.
template <class Data, class Interface>
class TestRun : protected Data, public Interface {
 protected:
  template <class Read, class Make>
  TestRun(const TestRequest& r, Read read, Make make, const PreparationTraits& traits)
      : Data(read(r.config)),
        Interface(
            r, Data::p, Data::container(), traits, [this, &r, read] { Data::p = read(r.config); },
            [this, make] { make(Data::p); }) {}
};

}  // namespace sandwall
