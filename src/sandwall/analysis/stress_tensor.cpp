#include "sandwall/analysis/stress_tensor.hpp"

namespace sandwall {

Tensor3 average_stress(const World& world, double volume) {
  Tensor3 sigma{};
  const ParticleStore& s = world.particles;
  const PairTable& t = world.pairs;
  for (std::size_t p = 0; p < t.size(); ++p) {
    if (!t.touching[p]) continue;
    const Vec3 d = s.position[t.second[p]] + t.shift(p) - s.position[t.first[p]];
    const Vec3 f = t.force_on_second[p];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) sigma[i][j] += d[i] * f[j];
  }
  // Wall contacts: f on the sphere is −F_wall, so −(x_c − x)⊗(−F_wall) = (x_c − x)⊗F_wall.
  const WallContactTable& w = world.wall_contacts;
  for (std::size_t c = 0; c < w.candidate_count(); ++c)
    for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot) {
      if (w.feature[slot] == kNoFeature) continue;
      const Vec3 branch = w.contact_point[slot] - s.position[w.sphere[c]];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) sigma[i][j] += branch[i] * w.force_on_wall[slot][j];
    }
  for (auto& row : sigma)
    for (double& v : row) v /= volume;
  return sigma;
}

}  // namespace sandwall
