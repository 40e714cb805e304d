#include "sandwall/scenarios/sphere_order.hpp"

#include "sandwall/particles/spatial_order.hpp"

namespace sandwall {

namespace {
double index_distance(World& world) {
  // The table as of the last rebuild holds every pair within reach.
  return mean_index_distance(world.pairs.first, world.pairs.second, world.particles.size());
}
}  // namespace

void SphereOrder::sort(World& world) {
  if (!world.prepared()) world.prepare();
  world.sort_spatially();  // the neighbours rebuilt, every contact's history carried
  reference = index_distance(world);
}

bool SphereOrder::keep(World& world, std::uint64_t stage_steps) {
  if (!check_due(stage_steps)) return false;
  if (index_distance(world) <= kDrift * reference) return false;
  sort(world);
  ++sorts;
  return true;
}

}  // namespace sandwall
