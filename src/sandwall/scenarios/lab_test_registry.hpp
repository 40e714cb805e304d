// The lab tests by name: `scenario = "..."` finds its test here, and so do run,
// check, resume, sweep, export, plot, the analysis and the Python module — nothing
// else chooses a test by its name. A test is a container, a loading and a summary on
// the one preparation (specimen_test.hpp); adding one is a file of its own and a
// line in lab_test_registry.cpp (docs/engine.md "Lab-test stages").
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/io/config.hpp"
#include "sandwall/io/config_key.hpp"
#include "sandwall/scenarios/lab_test.hpp"
#include "sandwall/scenarios/specimen.hpp"

namespace sandwall {

struct LabTestKind {
  std::string name;  // the value of `scenario`
  // Opens the test a configuration describes, every key validated: a fresh run, or
  // the interrupted run in `resume_dir` with the keys `assignments` sets
  // (kResumeSettable).
  std::function<std::unique_ptr<LabTest>(Config& config, const LabTestOptions& options,
                                         const std::optional<std::string>& resume_dir,
                                         const std::vector<std::string>& assignments)>
      open;
  // Validates every key as a run would, and a packing or saved specimen it starts
  // from, without running; returns the run directory.
  std::function<std::string(Config& config)> check;
  // The test's container as the configuration describes it before preparation: the
  // walls and grains a state of its run is read into (run_state.hpp).
  std::function<std::unique_ptr<Specimen>(Config& config)> container;
  // The declarations of the test's own keys (its sections; the shared ones are
  // shared_keys()), for the docs and `check --effective` (config_schema.hpp).
  std::function<std::vector<const ConfigKey*>()> keys;
  std::string series_table;                // the markdown table of its series.csv columns (docs/configuration.md)
  std::string plot_script;                 // tools/plot/ script drawing a run
  std::string sweep_plot_script;           // … and one drawing a sweep's table ("": none)
  std::vector<std::string> sweep_columns;  // the summary keys a sweep tabulates, in order
  bool analysed = false;                   // whether `sandwall analyze` (the shear zone's micro-scale analysis) applies
  // The key of the stress the specimen is prepared at ("triaxial.confining_stress"):
  // what sandwall.prepare(stress=...) sets, whatever the container.
  std::string preparation_stress_key;
};

// The keys of the sections every test reads ([run], [material], [grains], [time],
// [specimen], [checkpoint]).
std::vector<const ConfigKey*> shared_keys();

// Every registered test, in the order the docs list them.
const std::vector<LabTestKind>& lab_test_kinds();
std::vector<std::string> lab_test_names();
// The test of `config`'s `scenario` (required; an InputError lists the names).
const LabTestKind& find_lab_test(Config& config);

}  // namespace sandwall
