#include "sandwall/io/checkpoint.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>

#include "sandwall/core/error.hpp"
#include "sandwall/io/output_rank.hpp"

namespace sandwall {

void write_checkpoint(const RunDirectory& dir, const World& world, nlohmann::json driver, long series_bytes,
                      const std::string& note) {
  if (!writes_run_files()) return;
  std::filesystem::create_directories(dir.file("checkpoint"));
  const std::string name = fmt::format("state-{:012d}.bin", world.step_count());
  world.save_state(dir.file("checkpoint/" + name), note);
  driver["state_file"] = name;
  driver["series_bytes"] = series_bytes;
  driver["step"] = world.step_count();
  dir.write_json("checkpoint/driver.json", driver);
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("checkpoint")))
    if (entry.path().filename().string().rfind("state-", 0) == 0 && entry.path().filename() != name)
      std::filesystem::remove(entry.path());
}

std::optional<nlohmann::json> read_checkpoint(const RunDirectory& dir) {
  const std::string path = dir.file("checkpoint/driver.json");
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": unreadable checkpoint (" + e.what() + ")");
  }
}

std::string load_checkpoint_state(const RunDirectory& dir, const nlohmann::json& driver, World& world) {
  return world.load_state(dir.file("checkpoint/" + driver.at("state_file").get<std::string>()));
}

}  // namespace sandwall
