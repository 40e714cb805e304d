// Checkpoints of a long stage: checkpoint/driver.json (the driver's own state, the
// length of series.csv, the name of the state file) next to a World state file.
// The new state file is written under a new name first, then driver.json is replaced
// atomically, then the old state file is removed: a crash at any moment leaves a
// consistent pair, and resuming cuts series.csv back to the recorded length.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sandwall/io/run_directory.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

// The files of one checkpoint in checkpoint/: a test's preparation and loading use
// driver.json and state-*.bin; a loading of the user's own (own_loading.hpp) keeps its
// pair beside them under other names, so that the test's resume never takes it for
// its own.
struct CheckpointFiles {
  std::string driver = "driver.json";
  std::string state_prefix = "state-";
};

// Writes a checkpoint of `world` with `driver` (the stage's state; the keys
// state_file, series_bytes, series_digest and step are added, and the whole sealed
// with its checksum, sealed_json.hpp); `note` goes into the state file
// (World::save_state). `series`: where the stage's series stood (none: {}).
void write_checkpoint(const RunDirectory& dir, const World& world, nlohmann::json driver, const SeriesMark& series,
                      const std::string& note, const CheckpointFiles& files = {});

// The driver state of the last checkpoint, if there is one, its checksum verified
// (an InputError if it does not match). A driver written before drivers were sealed
// is read unverified and logged as such.
std::optional<nlohmann::json> read_checkpoint(const RunDirectory& dir, const CheckpointFiles& files = {});

// The series at `path` continued from where the checkpoint `driver` left it
// (CsvSeries::resume: cut back to its length, its rows checked against its digest —
// not for a driver of before series were digested).
CsvSeries resume_series(const std::string& path, const nlohmann::json& driver, const std::string& header);

// Removes the checkpoint (its driver and state files; the folder too when nothing
// else is in it): the run finished, or its saved specimen supersedes it.
void remove_checkpoint(const RunDirectory& dir, const CheckpointFiles& files = {});

// Loads the checkpoint's World state into `world` (built with the same walls) and
// checks it is the step the driver names; returns the state's note.
std::string load_checkpoint_state(const RunDirectory& dir, const nlohmann::json& driver, World& world);

}  // namespace sandwall
