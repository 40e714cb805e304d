// Keeping a specimen's spheres in spatial order while it is tested: sorted once
// after the preparation, and again whenever the specimen has flowed enough that
// the spheres of a contact have drifted apart in memory (the mean index distance
// of the pair table, spatial_order.hpp, doubled since the last sort). The test
// checks at fixed step counts of its stage and decides from the state alone, so
// the sorts fall on the same steps for any thread count and after a resume.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "sandwall/world/world.hpp"

namespace sandwall {

struct SphereOrder {
  static constexpr std::uint64_t kCheckSteps = 10'000;  // steps of the stage between checks
  static constexpr double kDrift = 2.0;                 // re-sort at this multiple of the reference

  double reference = 0.0;  // mean index distance right after the last sort
  std::int64_t sorts = 0;  // during the stage (the first, after preparation, not counted)

  // Whether step `stage_steps` of the stage is one at which keep() checks.
  static bool check_due(std::uint64_t stage_steps) { return stage_steps != 0 && stage_steps % kCheckSteps == 0; }
  // Sorts the spheres (World::sort_spatially) and takes the new reference.
  void sort(World& world);
  // Called after step `stage_steps` of the stage: at each check, sorts again when
  // the order has drifted. Returns whether it sorted.
  bool keep(World& world, std::uint64_t stage_steps);
};

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SphereOrder, reference, sorts)

}  // namespace sandwall
