#include "sandwall/analysis/coordination.hpp"

#include <vector>

namespace sandwall {

namespace {

double ratio(std::size_t a, std::size_t b) { return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }

}  // namespace

double Coordination::number() const { return ratio(sphere_contacts, grains); }

double Coordination::with_walls() const { return ratio(sphere_contacts + wall_contacts, grains); }

double Coordination::mechanical() const {
  const std::size_t loaded = grains - without_contact - with_one_contact;
  return ratio(sphere_contacts + wall_contacts - with_one_contact, loaded);
}

double Coordination::rattler_fraction() const { return ratio(without_contact + with_one_contact, grains); }

Coordination coordination(const World& world, double x_lo, double x_hi) {
  const ParticleStore& p = world.particles;
  std::vector<std::uint32_t> spheres(p.size(), 0), walls(p.size(), 0);
  const PairTable& pairs = world.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs.touching[k]) {
      ++spheres[pairs.first[k]];
      ++spheres[pairs.second[k]];
    }
  const WallContactTable& w = world.wall_contacts;
  for (std::size_t c = 0; c < w.candidate_count(); ++c)
    for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot)
      if (w.feature[slot] != kNoFeature) ++walls[w.sphere[c]];

  Coordination count;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.position[i].x < x_lo || p.position[i].x >= x_hi) continue;
    ++count.grains;
    count.sphere_contacts += spheres[i];
    count.wall_contacts += walls[i];
    const std::uint32_t contacts = spheres[i] + walls[i];
    if (contacts == 0) ++count.without_contact;
    if (contacts == 1) ++count.with_one_contact;
  }
  return count;
}

}  // namespace sandwall
