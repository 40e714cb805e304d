// The record a saved specimen carries beside its World state (specimen.state.json):
// what the test's shear stage starts from that the World does not hold — the solid
// volume, the grains lost in the preparation, the compaction's result, and the
// spheres' spatial order (its reference index distance decides when the shear
// re-sorts: without it a loaded specimen re-sorts at other steps and gives other bits
// than the run that saved it). Sealed with a checksum (sealed_json.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/scenarios/sphere_order.hpp"

namespace sandwall {

struct SpecimenRecord {
  double solid_volume = 0.0;  // m³, the grains' own (the wall shear's void ratio counts it)
  std::int64_t leaked = 0;    // grains that left the box during the preparation
  CompactionResult compaction;
  std::optional<SphereOrder> order;  // none in a record written before it was kept
  double preparation_wall_s = 0.0;   // s of wall time the preparation took
};

// Writes `record` as `<state>.json` of the run directory's specimen.state.
void write_specimen_record(const RunDirectory& dir, const SpecimenRecord& record);

// The record beside the state file `state_path` (`state_path` + ".json"); none when
// there is no such file and `required` is false (a triaxial specimen of before the
// record). An InputError when it is missing but required, unreadable, or its
// checksum does not match.
std::optional<SpecimenRecord> read_specimen_record(const std::string& state_path, bool required);

// The shear's sphere order as the record keeps it; a record without one (written
// before it was kept) leaves `order` as it is, and the log says the shear may re-sort
// at other steps than the run that saved the specimen.
void restore_sphere_order(SphereOrder& order, const std::optional<SpecimenRecord>& record,
                          const std::string& state_path, const RunDirectory& dir);

}  // namespace sandwall
