#include "sandwall/analysis/balance.hpp"

namespace sandwall {

double unbalanced_force_ratio(const World& world) {
  const ParticleStore& s = world.particles;
  double resultant = 0.0;
  for (const Vec3& f : s.force) resultant += norm(f);
  double contact = 0.0;
  std::size_t count = 0;
  for (std::size_t p = 0; p < world.pairs.size(); ++p)
    if (world.pairs.touching[p]) {
      contact += norm(world.pairs.force_on_second[p]);
      ++count;
    }
  const WallContactTable& w = world.wall_contacts;
  for (std::size_t k = 0; k < w.slot_count(); ++k)
    if (w.feature[k] != kNoFeature) {
      contact += norm(w.force_on_wall[k]);
      ++count;
    }
  if (count == 0 || contact == 0.0) return 1.0;
  return (resultant / static_cast<double>(s.size())) / (contact / static_cast<double>(count));
}

double coordination_number(const World& world) {
  if (world.particles.size() == 0) return 0.0;
  return 2.0 * static_cast<double>(world.contact_count()) / static_cast<double>(world.particles.size());
}

}  // namespace sandwall
