#include "sandwall/analysis/wall_contact_slip.hpp"

#include <vector>

namespace sandwall {

TouchingGrains touching_grains(const World& world, std::size_t wall, double x_lo, double x_hi) {
  const WallContactTable& w = world.wall_contacts;
  const ParticleStore& p = world.particles;
  std::vector<char> touching(p.size(), 0);
  for (std::size_t c = 0; c < w.candidate_count(); ++c) {
    if (w.wall[c] != wall) continue;
    for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot)
      if (w.feature[slot] != kNoFeature) touching[w.sphere[c]] = 1;
  }
  TouchingGrains t;
  double displacement = 0.0, rotation = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!touching[i] || p.position[i].x < x_lo || p.position[i].x >= x_hi) continue;
    displacement += p.displacement[i].x;
    rotation += p.rotation[i].z;
    ++t.grains;
  }
  if (t.grains > 0) {
    t.mean_displacement_x = displacement / static_cast<double>(t.grains);
    t.mean_rotation_z = rotation / static_cast<double>(t.grains);
  }
  return t;
}

}  // namespace sandwall
