#include "sandwall/io/checkpoint.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <fstream>

#include "sandwall/core/error.hpp"
#include "sandwall/io/output_rank.hpp"
#include "sandwall/io/sealed_json.hpp"

namespace sandwall {

void write_checkpoint(const RunDirectory& dir, const World& world, nlohmann::json driver, const SeriesMark& series,
                      const std::string& note, const CheckpointFiles& files) {
  if (!writes_run_files()) return;
  std::filesystem::create_directories(dir.file("checkpoint"));
  const std::string name = fmt::format("{}{:012d}.bin", files.state_prefix, world.step_count());
  world.save_state(dir.file("checkpoint/" + name), note);
  driver["state_file"] = name;
  driver["series_bytes"] = series.bytes;
  driver["series_digest"] = digest_hex(series.digest);
  driver["step"] = world.step_count();
  dir.write_json("checkpoint/" + files.driver, sealed(std::move(driver)));
  for (const auto& entry : std::filesystem::directory_iterator(dir.file("checkpoint")))
    if (entry.path().filename().string().rfind(files.state_prefix, 0) == 0 && entry.path().filename() != name)
      std::filesystem::remove(entry.path());
}

void remove_checkpoint(const RunDirectory& dir, const CheckpointFiles& files) {
  if (!writes_run_files()) return;
  const std::string folder = dir.file("checkpoint");
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(files.driver, 0) == 0 || name.rfind(files.state_prefix, 0) == 0)
      std::filesystem::remove(entry.path());
  }
  if (std::filesystem::is_empty(folder)) std::filesystem::remove(folder);
}

std::optional<nlohmann::json> read_checkpoint(const RunDirectory& dir, const CheckpointFiles& files) {
  const std::string path = dir.file("checkpoint/" + files.driver);
  if (!std::filesystem::exists(path)) return std::nullopt;
  std::ifstream in(path);
  nlohmann::json driver;
  try {
    driver = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": unreadable checkpoint (" + e.what() + ")");
  }
  if (!driver.is_object() || !driver.contains("state_file"))
    throw InputError(path + ": not a checkpoint of sandwall (no state_file)");
  if (!unseal(driver, path))
    dir.log("warning: " + path + " was written by an earlier version without a checksum; resumed unverified");
  return driver;
}

CsvSeries resume_series(const std::string& path, const nlohmann::json& driver, const std::string& header) {
  SeriesMark mark;
  mark.bytes = driver.at("series_bytes").get<long>();
  const bool digested = driver.contains("series_digest");
  if (digested) mark.digest = std::stoull(driver.at("series_digest").get<std::string>(), nullptr, 16);
  return CsvSeries::resume(path, mark, header, digested);
}

std::string load_checkpoint_state(const RunDirectory& dir, const nlohmann::json& driver, World& world) {
  const std::string path = dir.file("checkpoint/" + driver.at("state_file").get<std::string>());
  std::string note = world.load_state(path);
  if (driver.contains("step") && driver.at("step").get<std::uint64_t>() != world.step_count())
    throw InputError(fmt::format("{}: the state is of step {}, its checkpoint's driver.json of step {}", path,
                                 world.step_count(), driver.at("step").get<std::uint64_t>()));
  return note;
}

}  // namespace sandwall
