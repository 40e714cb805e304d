#include "sandwall/scenarios/grain_growth.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "sandwall/core/error.hpp"
#include "sandwall/world/largest_overlap.hpp"

namespace sandwall {

double placement_radius_factor(const PlacementSettings& placement, double estimated_void_ratio, int dimensions) {
  const double fill = placement.solid_fraction * (1.0 + estimated_void_ratio);
  return std::min(1.0, dimensions == 2 ? std::sqrt(fill) : std::cbrt(fill));
}

std::function<bool()> growth_pause(const World& world, std::optional<double> max_overlap) {
  if (!max_overlap) return {};
  return [&world, limit = *max_overlap] { return largest_overlap_fraction(world) > limit; };
}

std::string growing_line(const GrainGrowth& growth, std::uint64_t steps, const std::string& extra) {
  std::string line = fmt::format("growing: radii {:.3f}·R{}  steps={}", growth.factor_at(growth.progress, steps), extra,
                                 growth.progress);
  if (growth.paused > 0) line += fmt::format(" (and {} waiting for the walls)", growth.paused);
  return line;
}

std::uint64_t grow_grains(World& world, GrainGrowth& growth, std::uint64_t steps, std::uint64_t check_every,
                          const std::function<void(std::uint64_t)>& check, const std::function<bool()>& pause,
                          std::uint64_t max_steps) {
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
  const std::uint64_t before = growth.progress + growth.paused;
  while (growth.progress < total) {
    if (!growth.waiting && growth.progress % kSetEvery == 0) set_factor(growth.factor_at(growth.progress, total));
    world.step();
    ++(growth.waiting ? growth.paused : growth.progress);
    if ((growth.progress + growth.paused) % check_every == 0) {
      // Decided before the check, so that its checkpoint holds the decision.
      growth.waiting = growth.progress < total && pause && pause();
      if (check) check(growth.progress);
    }
    if (growth.paused > max_steps)
      throw NumericalError(fmt::format(
          "the grains waited more than {} steps for the walls to make room for them (specimen.max_steps), at {} "
          "of their {} steps of growth: the container's walls do not move away",
          max_steps, growth.progress, total));
  }
  radius.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) radius[i] = growth.final_radius[p.id[i]];
  world.set_radii(radius);
  world.invalidate_neighbors();
  growth.done = true;
  growth.waiting = false;
  return growth.progress + growth.paused - before;
}

}  // namespace sandwall
