#include "sandwall/scenarios/lab_test_registry.hpp"

#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/oedometer.hpp"
#include "sandwall/scenarios/packing_specimen.hpp"
#include "sandwall/scenarios/triaxial.hpp"
#include "sandwall/scenarios/wall_shear.hpp"

namespace sandwall {

const std::vector<LabTestKind>& lab_test_kinds() {
  static const std::vector<LabTestKind> kinds{wall_shear_kind(), triaxial_kind(), oedometer_kind()};
  return kinds;
}

std::vector<const ConfigKey*> shared_keys() {
  std::vector<const ConfigKey*> keys;
  for (const auto& section :
       {run_keys(), material_keys(), grain_keys(), time_keys(), preparation_keys(), packing_keys(), checkpoint_keys()})
    keys.insert(keys.end(), section.begin(), section.end());
  return keys;
}

std::vector<std::string> lab_test_names() {
  std::vector<std::string> names;
  for (const LabTestKind& kind : lab_test_kinds()) names.push_back(kind.name);
  return names;
}

const LabTestKind& find_lab_test(Config& config) {
  if (!config.has("scenario"))
    config.fail("scenario", "missing: say which test this file runs, e.g. scenario = \"wall_shear\"");
  const std::string name = config.choice("scenario", "wall_shear", lab_test_names());
  for (const LabTestKind& kind : lab_test_kinds())
    if (kind.name == name) return kind;
  return lab_test_kinds().front();  // not reached: choice() refuses any other name
}

}  // namespace sandwall
