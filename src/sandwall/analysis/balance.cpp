#include "sandwall/analysis/balance.hpp"

#include <vector>

namespace sandwall {

namespace {

// The unbalanced force ratio's three sums over one part of a decomposed specimen,
// added in the whole specimen's order (DomainExchange::sum_in_order): the free
// spheres by index, then the bodies (each owned, with its members, by one part) by
// index; the touching pairs by (first, second), then the attached wall slots by
// (sphere, wall, slot) — the order of World's tables in one process.
double unbalanced_force_ratio_of_parts(const World& world, DomainExchange& exchange) {
  const ParticleStore& s = world.particles;
  const Clumps& c = world.clumps;
  std::vector<OrderedTerm> resultants, contacts;
  std::uint64_t spheres = 0, count = 0;
  for (std::uint32_t i = 0; i < s.size(); ++i)
    if (exchange.owns(i) && (c.body_of.empty() || c.body_of[i] == Clumps::kNoBody)) {
      resultants.push_back({{0, exchange.global_index(i)}, norm(s.force[i])});
      ++spheres;
    }
  for (std::uint32_t b = 0; b < c.size(); ++b) {
    resultants.push_back({{1, exchange.global_body(b)}, norm(c.resultant(s, b, world.settings.gravity))});
    ++spheres;
  }
  const PairTable& pairs = world.pairs;
  for (std::size_t p = 0; p < pairs.size(); ++p)
    if (pairs.touching[p] && exchange.owns(pairs.first[p])) {
      const std::uint64_t a = exchange.global_index(pairs.first[p]), b = exchange.global_index(pairs.second[p]);
      contacts.push_back({{0, (a << 32) | b}, norm(pairs.force_on_second[p])});
      ++count;
    }
  const WallContactTable& w = world.wall_contacts;
  for (std::size_t c = 0; c < w.candidate_count(); ++c)
    for (std::uint32_t k = w.slot_start[c]; k < w.slot_start[c + 1]; ++k)
      if (w.feature[k] != kNoFeature) {
        const std::uint64_t slot = (static_cast<std::uint64_t>(w.wall[c]) << 8) | (k - w.slot_start[c]);
        contacts.push_back({{1 + exchange.global_index(w.sphere[c]), slot}, norm(w.force_on_wall[k])});
        ++count;
      }
  const double resultant = exchange.sum_in_order(std::move(resultants));
  const double contact = exchange.sum_in_order(std::move(contacts));
  spheres = exchange.sum(spheres);
  count = exchange.sum(count);
  if (count == 0 || contact == 0.0) return 1.0;
  return (resultant / static_cast<double>(spheres)) / (contact / static_cast<double>(count));
}

}  // namespace

double unbalanced_force_ratio(const World& world) {
  if (DomainExchange* exchange = world.exchange()) return unbalanced_force_ratio_of_parts(world, *exchange);
  const ParticleStore& s = world.particles;
  // Per grain: a free sphere's resultant, a clump's (its members' forces hold one
  // another only through the body).
  const Clumps& c = world.clumps;
  double resultant = 0.0;
  std::size_t grains = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (c.body_of.empty() || c.body_of[i] == Clumps::kNoBody) {
      resultant += norm(s.force[i]);
      ++grains;
    }
  for (std::size_t b = 0; b < c.size(); ++b) resultant += norm(c.resultant(s, b, world.settings.gravity));
  grains += c.size();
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
  return (resultant / static_cast<double>(grains)) / (contact / static_cast<double>(count));
}

std::size_t sphere_count(const World& world) {
  DomainExchange* exchange = world.exchange();
  if (!exchange) return world.particles.size();
  std::uint64_t own = 0;
  for (std::uint32_t i = 0; i < world.particles.size(); ++i) own += exchange->owns(i) ? 1 : 0;
  return static_cast<std::size_t>(exchange->sum(own));
}

double coordination_number(const World& world) {
  std::uint64_t contacts = world.contact_count();
  // Per grain: a clump counts once, its members' contacts with other grains all its own.
  std::uint64_t members = world.clumps.member.size(), bodies = world.clumps.size();
  if (DomainExchange* exchange = world.exchange()) {
    // Each pair once: on the part that owns its first sphere; each body on its owner's.
    contacts = 0;
    for (std::size_t p = 0; p < world.pairs.size(); ++p)
      contacts += world.pairs.touching[p] && exchange->owns(world.pairs.first[p]) ? 1 : 0;
    contacts = exchange->sum(contacts);
    members = exchange->sum(members);
    bodies = exchange->sum(bodies);
  }
  const std::size_t grains = sphere_count(world) - members + bodies;
  if (grains == 0) return 0.0;
  return 2.0 * static_cast<double>(contacts) / static_cast<double>(grains);
}

}  // namespace sandwall
