#include "sandwall/scenarios/grain_growth.hpp"

#include <algorithm>
#include <cmath>

namespace sandwall {

double placement_radius_factor(const PlacementSettings& placement, double estimated_void_ratio, int dimensions) {
  const double fill = placement.solid_fraction * (1.0 + estimated_void_ratio);
  return std::min(1.0, dimensions == 2 ? std::sqrt(fill) : std::cbrt(fill));
}

std::uint64_t grow_grains(World& world, GrainGrowth& growth, std::uint64_t steps, std::uint64_t check_every,
                          const std::function<void(std::uint64_t)>& check, std::uint64_t first) {
  if (growth.done) return 0;
  // Radii are set every few steps: often enough that each change is a small part of
  // a contact's overlap, rarely enough that the mass updates cost nothing.
  constexpr std::uint64_t kSetEvery = 10;
  const ParticleStore& p = world.particles;
  std::vector<double> radius(p.size());
  const auto set_factor = [&](double f) {
    radius.resize(p.size());  // grains may have left the box
    for (std::size_t i = 0; i < p.size(); ++i) radius[i] = f * growth.final_radius[p.id[i]];
    world.set_radii(radius);
  };
  const std::uint64_t total = std::max<std::uint64_t>(steps, 1);
  for (std::uint64_t done = first; done < total; ++done) {
    if (done % kSetEvery == 0) set_factor(growth.factor_at(done, total));
    world.step();
    if ((done + 1) % check_every == 0 && check) check(done + 1);
  }
  radius.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) radius[i] = growth.final_radius[p.id[i]];
  world.set_radii(radius);
  world.invalidate_neighbors();
  growth.done = true;
  return total - first;
}

}  // namespace sandwall
