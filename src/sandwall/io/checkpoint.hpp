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

// Writes a checkpoint of `world` with `driver` (the stage's state; the keys
// state_file, series_bytes and step are added); `note` goes into the state file
// (World::save_state).
void write_checkpoint(const RunDirectory& dir, const World& world, nlohmann::json driver, long series_bytes,
                      const std::string& note);

// The driver state of the last checkpoint, if there is one.
std::optional<nlohmann::json> read_checkpoint(const RunDirectory& dir);

// Loads the checkpoint's World state into `world` (built with the same walls);
// returns the state's note.
std::string load_checkpoint_state(const RunDirectory& dir, const nlohmann::json& driver, World& world);

}  // namespace sandwall
