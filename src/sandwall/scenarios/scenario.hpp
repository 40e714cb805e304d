// A configuration file run, checked or resumed through the test its `scenario` names
// (lab_test_registry.hpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/lab_test.hpp"

namespace sandwall {

// The lab test a configuration describes (its `scenario`): every key validated, its
// run directory opened for a fresh run, its stages still to run (lab_test.hpp).
std::unique_ptr<LabTest> open_lab_test(Config& config, const LabTestOptions& options);

// Validates every key; runs the scenario unless check_only. Returns the run directory.
// A run directory that holds files already is refused unless `overwrite`. `ranks`:
// the MPI ranks the test's loading is decomposed over (LabTestOptions).
std::string run_scenario(Config& config, bool check_only, bool progress = true, bool plots = true,
                         bool overwrite = false, const Communicator* ranks = nullptr);

// Continues the interrupted run in `run_dir` from its last checkpoint (bit-identical
// to a run never interrupted), else from its saved specimen, else from the start;
// `threads` ≥ 0 replaces run.threads for this process (no result depends on it).
// `assignments` ("section.key=value"): the keys a resume may set, kResumeSettable.
std::string resume_scenario(const std::string& run_dir, bool progress = true, bool plots = true, int threads = -1,
                            const std::vector<std::string>& assignments = {}, const Communicator* ranks = nullptr);

}  // namespace sandwall
