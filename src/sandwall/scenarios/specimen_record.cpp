#include "sandwall/scenarios/specimen_record.hpp"

#include <filesystem>

#include "sandwall/core/error.hpp"
#include "sandwall/io/sealed_json.hpp"

namespace sandwall {

void write_specimen_record(const RunDirectory& dir, const SpecimenRecord& record) {
  nlohmann::json j = {{"solid_volume", record.solid_volume},
                      {"leaked", record.leaked},
                      {"compaction", record.compaction},
                      {"preparation_wall_s", record.preparation_wall_s}};
  if (record.order) j["order"] = *record.order;
  dir.write_json("specimen.state.json", sealed(std::move(j)));
}

std::optional<SpecimenRecord> read_specimen_record(const std::string& state_path, bool required) {
  const std::string path = state_path + ".json";
  if (!std::filesystem::exists(path)) {
    if (!required) return std::nullopt;
    throw InputError(path + ": missing (the specimen's solid volume, leak count, compaction and sphere order)");
  }
  nlohmann::json j = read_json(path);
  unseal(j, path);
  try {
    SpecimenRecord r;
    r.solid_volume = j.at("solid_volume").get<double>();
    r.leaked = j.at("leaked").get<std::int64_t>();
    r.compaction = j.at("compaction").get<CompactionResult>();
    r.preparation_wall_s = j.value("preparation_wall_s", 0.0);
    if (j.contains("order")) r.order = j.at("order").get<SphereOrder>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": unreadable (" + std::string(e.what()) + ")");
  }
}

void restore_sphere_order(SphereOrder& order, const std::optional<SpecimenRecord>& record,
                          const std::string& state_path, const RunDirectory& dir) {
  if (record && record->order) {
    order = *record->order;
    return;
  }
  dir.log("warning: " + state_path +
          " has no record of its spheres' order (saved by an earlier version): the shear re-sorts them at other "
          "steps than the run that saved it would have, so its bits differ from that run's in the last places");
}

}  // namespace sandwall
