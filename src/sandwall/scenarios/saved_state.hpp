// A saved state and the configuration that loads it (docs/configuration.md "Loading
// a saved state"). Every state a test writes — the prepared specimen, checkpoints,
// snapshots, a failure — carries the effective configuration of the run that wrote
// it, so that loading can say what does not match instead of running on silently:
//   - a loaded specimen (specimen.load) keeps its grains, their contacts and the
//     box's walls where they are; the grains and box settings must be those it was
//     prepared with. The material and every setting of the test are the loading
//     configuration's;
//   - a resume continues the run exactly: its whole configuration must be the one
//     the checkpoint was written with, but for what does not change the result
//     (kResumeFree).
#pragma once

#include <string>
#include <vector>

#include "sandwall/world/world.hpp"

namespace sandwall {

// Which keys of a configuration a comparison looks at: an entry ending in '.' is a
// section prefix ("grains."), any other a whole key ("scenario").
struct KeySelection {
  std::vector<std::string> include;
  std::vector<std::string> exclude;
  bool selects(const std::string& key) const;
};

// A key, among those selected, in which two effective configurations (TOML text)
// differ, with its value in each.
struct KeyDifference {
  std::string key;
  std::string stored;   // the value in the state's configuration, or "(missing)"
  std::string current;  // the value in the loading configuration, or "(missing)"
};
std::vector<KeyDifference> configuration_differences(const std::string& stored, const std::string& current,
                                                     const KeySelection& keys);

// The settings a resume may change: where the run directory is, how many threads,
// how often progress and checkpoints come — none changes a bit of the result.
extern const KeySelection kResumeFree;

// The keys `sandwall resume --set` may set: caps on a preparation stage still under
// way, which leave the run the one a fresh run with them would have been as long as
// the stage has not gone past them (the drivers check that).
inline const std::vector<std::string> kResumeSettable{"specimen.compaction_steps"};

// The note stored with a state: the effective configuration without the settings
// that change no result (kResumeFree), so that identical runs write identical files
// wherever they run and on any number of threads.
std::string state_note(const std::string& effective);

// Refuses (InputError) a loaded specimen whose setup differs from `current` in the
// `specimen_keys`; a state without a note (format version 1) is taken as it is.
void check_loaded_specimen(const std::string& path, const std::string& note, const std::string& current,
                           const KeySelection& specimen_keys);

// Refuses (InputError) resuming `run_dir` when its configuration is not the one the
// state `path` was written with (beyond kResumeFree); `what` names the state
// ("the checkpoint", "the prepared specimen").
void check_resumed_state(const std::string& run_dir, const std::string& what, const std::string& note,
                         const std::string& current);

// Refuses (InputError) a config.effective.toml that does not read back as itself
// (emptied, keys removed): it is not the record of a run any more.
void check_effective_file(const std::string& run_dir, const std::string& file_text, const std::string& reread);

// A loaded specimen takes the loading configuration's materials and wall surfaces
// (`fresh` is the World that configuration builds); masses and inertias follow a
// changed density.
void apply_configured_materials(World& loaded, const World& fresh);

// What `check` verifies of a specimen.load: the state file's checksum (read through,
// not loaded) and that it was prepared with this configuration's grains and box, as
// load_specimen would at the start of the run.
void check_specimen_file(const std::string& path, const std::string& state_note, const KeySelection& specimen_keys);

// A specimen to start the test from: `world` (built by the configuration, `fresh` a
// second such World) loads `path`, which is checked as the configuration's
// specimen.load (`loaded_by_key`: the `specimen_keys` must match) or else as the run
// directory's own prepared specimen being resumed (everything must match), and then
// takes the configuration's materials.
void load_specimen(World& world, const World& fresh, const std::string& path, bool loaded_by_key,
                   const KeySelection& specimen_keys, const std::string& run_dir, const std::string& state_note);

}  // namespace sandwall
