#include "sandwall/world/time_step.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/world/body_time_step.hpp"
#include "sandwall/world/domain_exchange.hpp"

namespace sandwall {

CriticalStepParts critical_time_step_parts(const World& world) {
  const ParticleStore& particles = world.particles;
  const PairTable& pairs = world.pairs;
  const WallContactTable& wall_contacts = world.wall_contacts;
  const WorldSettings& settings = world.settings;
  const std::size_t n = particles.size();
  std::vector<double> translational(n, 0.0), rotational(n, 0.0);
  // A clump's members are bounded as spheres and their bodies as bodies (body_time_step.hpp).
  const bool bodies = !world.clumps.empty();
  BodyStiffness body_stiffness(world);
  const auto add = [&](std::size_t i, const ContactResponse& r, double arm, double radius_product, double beta) {
    translational[i] += r.normal_stiffness;
    rotational[i] += r.tangential_stiffness * arm * arm + beta * r.tangential_stiffness * radius_product;
  };
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (!pairs.touching[p]) continue;
    const std::uint32_t a = pairs.first[p], b = pairs.second[p];
    const double ra = particles.radius[a], rb = particles.radius[b];
    const double overlap = ra + rb - norm(particles.position[b] + pairs.shift(p) - particles.position[a]);
    if (overlap <= 0.0) continue;
    if (overlap > settings.max_overlap_fraction * std::min(ra, rb)) {
      const Vec3 xa = particles.position[a];
      throw NumericalError(fmt::format(
          "step {}: spheres {} and {} overlap by {:.3f} of the smaller radius (limit {}) at ({:.4g}, {:.4g}, {:.4g}) "
          "m: the contacts no longer hold the grains apart — the time step ({:.3g} s) is too large, a wall moves "
          "too fast, or grains are jammed against a rigid wall edge (time.max_overlap_fraction sets the limit)",
          world.step_count(), particles.id[a], particles.id[b], overlap / std::min(ra, rb),
          settings.max_overlap_fraction, xa.x, xa.y, xa.z, world.time_step()));
    }
    ContactKinematics k;
    k.overlap = overlap;
    k.effective_radius = ra * rb / (ra + rb);
    k.radius_product = ra * rb;
    std::visit(
        [&](const auto& law) {
          using Law = std::decay_t<decltype(law)>;
          const NormalResponse nr = Law::NormalSlot::respond(law.normal, k);
          ContactResponse r;
          r.normal_stiffness = nr.stiffness;
          r.tangential_stiffness = nr.tangential_stiffness;
          double beta = 0.0;
          if constexpr (std::is_same_v<typename Law::RollingSlot, LinearRolling>)
            beta = law.rolling.stiffness_coefficient;
          add(a, r, ra, k.radius_product, beta);
          add(b, r, rb, k.radius_product, beta);
          if (bodies) {
            const Vec3 xa = particles.position[a], xb = particles.position[b];
            const Vec3 normal = (1.0 / (ra + rb - overlap)) * (xb + pairs.shift(p) - xa);  // from A to B
            const double rolling = beta * r.tangential_stiffness * k.radius_product;
            body_stiffness.add(a, xa + (ra - 0.5 * overlap) * normal, normal, r.normal_stiffness,
                               r.tangential_stiffness, rolling);
            body_stiffness.add(b, xb - (rb - 0.5 * overlap) * normal, normal, r.normal_stiffness,
                               r.tangential_stiffness, rolling);
          }
        },
        world.pair_law(particles.material[a], particles.material[b]));
  }
  for (std::size_t c = 0; c < wall_contacts.candidate_count(); ++c) {
    const std::uint32_t s = wall_contacts.sphere[c];
    for (std::uint32_t slot = wall_contacts.slot_start[c]; slot < wall_contacts.slot_start[c + 1]; ++slot) {
      if (wall_contacts.feature[slot] == kNoFeature) continue;
      const double kn = wall_contacts.normal_stiffness[slot];
      const double r = particles.radius[s];
      const double overlap = 2.0 * (r - norm(wall_contacts.contact_point[slot] - particles.position[s]));
      if (overlap > settings.max_overlap_fraction * r) {
        const Vec3 x = particles.position[s];
        throw NumericalError(fmt::format(
            "step {}: sphere {} overlaps wall '{}' by {:.3f} of its radius (limit {}) at ({:.4g}, {:.4g}, {:.4g}) m: "
            "the time step ({:.3g} s) is too large, the wall moves too fast, or the grain is jammed against it "
            "(time.max_overlap_fraction sets the limit)",
            world.step_count(), particles.id[s], world.walls[wall_contacts.wall[c]].name, overlap / r,
            settings.max_overlap_fraction, x.x, x.y, x.z, world.time_step()));
      }
      translational[s] += kn;
      rotational[s] += kn * particles.radius[s] * particles.radius[s];
      if (bodies) {
        const Vec3 to_wall = wall_contacts.contact_point[slot] - particles.position[s];
        body_stiffness.add(s, wall_contacts.contact_point[slot], (1.0 / norm(to_wall)) * to_wall, kn, kn, 0.0);
      }
    }
  }
  CriticalStepParts parts;
  parts.contact_step = std::numeric_limits<double>::infinity();
  parts.p_wave_step = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (translational[i] > 0.0) {
      parts.any_contact = true;
      parts.contact_step = std::min(parts.contact_step, std::sqrt(particles.mass[i] / translational[i]));
    }
    if (rotational[i] > 0.0)
      parts.contact_step =
          std::min(parts.contact_step, std::sqrt(1.0 / (particles.inverse_inertia[i] * rotational[i])));
    // The time a P-wave needs to cross the sphere: the estimate before any contact.
    const Material& m = world.materials[particles.material[i]];
    parts.p_wave_step = std::min(parts.p_wave_step, particles.radius[i] * std::sqrt(m.density / m.contact_modulus));
  }
  if (bodies) parts.contact_step = std::min(parts.contact_step, body_stiffness.critical_step());
  return parts;
}

double combine_critical_time_step(const CriticalStepParts& parts) {
  const double dt = parts.any_contact ? parts.contact_step : std::min(parts.contact_step, parts.p_wave_step);
  return std::isfinite(dt) ? dt : 1e-6;  // an empty world: any step will do
}

double estimate_critical_time_step(const World& world) {
  CriticalStepParts parts = critical_time_step_parts(world);
  if (DomainExchange* exchange = world.exchange()) {
    parts.contact_step = exchange->min(parts.contact_step);
    parts.any_contact = exchange->any(parts.any_contact);
    parts.p_wave_step = exchange->min(parts.p_wave_step);
  }
  return combine_critical_time_step(parts);
}

}  // namespace sandwall
