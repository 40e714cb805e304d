#include "sandwall/world/largest_overlap.hpp"

#include <algorithm>

#include "sandwall/world/domain_exchange.hpp"

namespace sandwall {

double largest_overlap_fraction(const World& world) {
  const ParticleStore& particles = world.particles;
  const PairTable& pairs = world.pairs;
  const WallContactTable& wall_contacts = world.wall_contacts;
  double largest = 0.0;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (!pairs.touching[p]) continue;
    const std::uint32_t a = pairs.first[p], b = pairs.second[p];
    const double ra = particles.radius[a], rb = particles.radius[b];
    const double overlap = ra + rb - norm(particles.position[b] + pairs.shift(p) - particles.position[a]);
    largest = std::max(largest, overlap / std::min(ra, rb));
  }
  // A wall contact's point is the sphere's centre moved half the overlap towards the
  // wall (as in the time step's guard, time_step.cpp).
  for (std::size_t c = 0; c < wall_contacts.candidate_count(); ++c) {
    const std::uint32_t s = wall_contacts.sphere[c];
    const double r = particles.radius[s];
    for (std::uint32_t slot = wall_contacts.slot_start[c]; slot < wall_contacts.slot_start[c + 1]; ++slot) {
      if (wall_contacts.feature[slot] == kNoFeature) continue;
      const double overlap = 2.0 * (r - norm(wall_contacts.contact_point[slot] - particles.position[s]));
      largest = std::max(largest, overlap / r);
    }
  }
  // A part lists every pair and wall contact of its own spheres: the largest over the
  // parts is the whole specimen's.
  if (DomainExchange* exchange = world.exchange()) largest = exchange->max(largest);
  return largest;
}

}  // namespace sandwall
