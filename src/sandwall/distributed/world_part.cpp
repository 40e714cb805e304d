#include "sandwall/distributed/world_part.hpp"

#if SANDWALL_HAVE_MPI

#include <algorithm>
#include <stdexcept>

#include "sandwall/core/error.hpp"
#include "sandwall/distributed/rank_records.hpp"

namespace sandwall {
namespace {

using namespace rank_records;

// A pair's whole row, for the assembled whole specimen.
struct PairRowRecord {
  std::uint32_t first, second;  // global indices, first < second
  std::uint8_t image, touching;
  ContactHistory history;
  Vec3 force_on_second, torque_on_first, torque_on_second;
};

// A wall candidate's head; its triangles and slots follow it.
struct CandidateRecord {
  std::uint32_t sphere, wall, slots, triangles;  // global index of the sphere
};

// A wall contact slot's whole row.
struct SlotRowRecord {
  std::uint32_t feature;
  ContactHistory history;
  Vec3 force_on_wall, torque_on_sphere, moment_on_wall, contact_point;
  double normal_stiffness;
};

// Cuts of equal measured work: each rank's seconds per own sphere since `previous`
// began, a sphere weighing that of the rank owning its place there. A rank that
// measured nothing (no step yet) leaves the cuts of equal counts.
SlabDecomposition measured_cuts(const std::vector<Vec3>& place, const SlabExchange& previous, int parts) {
  const std::vector<double> work = previous.work_by_rank();
  std::vector<std::uint64_t> count(work.size(), 0);
  for (const Vec3& x : place) ++count[previous.owner_of(x.x)];
  std::vector<double> per_sphere(work.size());
  for (std::size_t r = 0; r < work.size(); ++r) {
    if (!(work[r] > 0.0) || count[r] == 0) return SlabDecomposition::balanced(place, parts);
    per_sphere[r] = work[r] / static_cast<double>(count[r]);
  }
  std::vector<double> weight(place.size());
  for (std::size_t i = 0; i < place.size(); ++i) weight[i] = per_sphere[previous.owner_of(place[i].x)];
  return SlabDecomposition::weighted(place, weight, parts);
}

// The bodies of `whole` whose members the part owns (`own`, by the whole's sphere
// index; `local`, the part's index of each), in the whole's order, as the part's.
void keep_own_bodies(const World& whole, const std::vector<std::uint8_t>& own, const std::vector<std::uint32_t>& local,
                     WorldPart& part) {
  const Clumps& c = whole.clumps;
  std::vector<TravellingBody> bodies;
  std::vector<std::uint32_t> global_body;
  for (std::size_t b = 0; b < c.size(); ++b) {
    if (!own[c.member[c.member_start[b]]]) continue;
    bodies.push_back(travelling_body(c, b, static_cast<std::uint32_t>(b)));
    global_body.push_back(static_cast<std::uint32_t>(b));
  }
  fill_bodies(part.world.clumps, bodies, part.world.particles.size(), [&](std::uint32_t g) { return local[g]; });
  part.exchange->set_bodies(std::move(global_body));
}

// A prepared whole (loaded from a state file, or stepped): each part keeps its
// spheres, own and ghosts, and the rows of the whole's tables it lists — the pairs
// with a sphere of its own, the wall candidates of its own spheres — with every
// history and force row, and steps on from the whole's neighbour lists.
std::unique_ptr<WorldPart> split_prepared(const World& whole, const Communicator& comm, const SlabExchange* previous) {
  const ParticleStore& all = whole.particles;
  const std::size_t n = all.size();
  // Ownership and ghosts as the last rebuild decided them, from the places it
  // listed the neighbours at; a World whose next step rebuilds anyway is cut by its
  // positions now.
  const bool placed = whole.positions_at_rebuild().size() == n;
  const std::vector<Vec3>& place = placed ? whole.positions_at_rebuild() : all.position;
  const double r_max = n ? *std::max_element(all.radius.begin(), all.radius.end()) : 0.0;
  // A member of a body lies within the reach of its body's place of ownership.
  const bool bodies = !whole.clumps.body_of.empty();
  const std::vector<Vec3> owner_place = bodies ? owner_places(whole.clumps, place) : place;
  const double halo = 2.0 * r_max + whole.skin() + (bodies ? member_reach(whole.clumps, place) : 0.0);
  SlabDecomposition slabs = previous ? measured_cuts(owner_place, *previous, comm.size())
                                     : SlabDecomposition::balanced(owner_place, comm.size());
  const int me = comm.rank();
  std::vector<std::uint32_t> local(n, kRemovedSphere);  // the part's index of each sphere of the whole
  std::vector<std::uint8_t> own(n, 0);
  std::vector<std::uint32_t> rows;
  std::vector<int> holders;
  for (std::uint32_t g = 0; g < n; ++g) {
    slabs.holders(place[g].x, halo, holders);
    if (std::find(holders.begin(), holders.end(), me) == holders.end()) continue;
    local[g] = static_cast<std::uint32_t>(rows.size());
    rows.push_back(g);
    own[g] = slabs.owner(owner_place[g].x) == me ? 1 : 0;
  }
  ParticleStore spheres = all;
  spheres.permute(rows);
  std::vector<Vec3> part_place(rows.size()), part_owner_place(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    part_place[k] = place[rows[k]];
    part_owner_place[k] = owner_place[rows[k]];
  }

  const PairTable& pairs = whole.pairs;
  const bool forces = pairs.force_on_second.size() == pairs.size();
  PairTable part_pairs;
  std::vector<ContactHistory> history;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs.first[k], b = pairs.second[k];
    if (!own[a] && !own[b]) continue;
    // Both within R_a + R_b + skin of each other at the rebuild: the halo holds both.
    if (local[a] == kRemovedSphere || local[b] == kRemovedSphere)
      throw std::logic_error("a listed pair reaches beyond the halo of a slab");
    part_pairs.first.push_back(local[a]);
    part_pairs.second.push_back(local[b]);
    part_pairs.image.push_back(pairs.image[k]);
    part_pairs.touching.push_back(pairs.touching[k]);
    history.push_back(pairs.history.get(k));
    if (forces) {
      part_pairs.force_on_second.push_back(pairs.force_on_second[k]);
      part_pairs.torque_on_first.push_back(pairs.torque_on_first[k]);
      part_pairs.torque_on_second.push_back(pairs.torque_on_second[k]);
    }
  }
  part_pairs.history.resize(history.size());
  for (std::size_t k = 0; k < history.size(); ++k) part_pairs.history.set(k, history[k]);

  const WallContactTable& walls = whole.wall_contacts;
  WallContactTable part_walls;
  part_walls.slot_start.push_back(0);
  part_walls.triangle_start.push_back(0);
  for (std::size_t c = 0; c < walls.candidate_count(); ++c) {
    if (!own[walls.sphere[c]]) continue;
    part_walls.sphere.push_back(local[walls.sphere[c]]);
    part_walls.wall.push_back(walls.wall[c]);
    part_walls.triangles.insert(part_walls.triangles.end(), walls.triangles.begin() + walls.triangle_start[c],
                                walls.triangles.begin() + walls.triangle_start[c + 1]);
    part_walls.triangle_start.push_back(static_cast<std::uint32_t>(part_walls.triangles.size()));
    for (std::uint32_t k = walls.slot_start[c]; k < walls.slot_start[c + 1]; ++k) {
      part_walls.feature.push_back(walls.feature[k]);
      part_walls.history.push_back(walls.history[k]);
      part_walls.force_on_wall.push_back(walls.force_on_wall[k]);
      part_walls.torque_on_sphere.push_back(walls.torque_on_sphere[k]);
      part_walls.moment_on_wall.push_back(walls.moment_on_wall[k]);
      part_walls.contact_point.push_back(walls.contact_point[k]);
      part_walls.normal_stiffness.push_back(walls.normal_stiffness[k]);
    }
    part_walls.slot_start.push_back(static_cast<std::uint32_t>(part_walls.feature.size()));
  }

  auto part = std::make_unique<WorldPart>();
  part->world = whole;
  part->world.replace_rows(std::move(spheres), std::move(part_pairs), std::move(part_walls),
                           placed ? part_place : std::vector<Vec3>{});
  part->exchange =
      std::make_unique<SlabExchange>(comm, std::move(slabs), std::move(rows), part_place, part_owner_place, halo);
  if (bodies) keep_own_bodies(whole, own, local, *part);
  part->world.set_exchange(part->exchange.get());
  return part;
}

}  // namespace

std::unique_ptr<WorldPart> split_world(const World& whole, const Communicator& comm, const SlabExchange* previous) {
  if (whole.domain.periodic[0]) throw InputError("a specimen periodic along x cannot yet be cut into slabs along x");
  if (whole.exchange()) throw InputError("a World split between ranks already is split again");
  if (whole.prepared()) return split_prepared(whole, comm, previous);
  auto part = std::make_unique<WorldPart>();
  World& w = part->world;
  w.materials = whole.materials;
  w.walls = whole.walls;
  w.domain = whole.domain;
  w.settings = whole.settings;
  if (!(w.settings.skin > 0.0)) w.settings.skin = whole.automatic_skin();
  w.controllers = whole.controllers;

  w.clumps.templates = whole.clumps.templates;
  const ParticleStore& all = whole.particles;
  const bool bodies = !whole.clumps.body_of.empty();
  const std::vector<Vec3> owner_place = bodies ? owner_places(whole.clumps, all.position) : all.position;
  SlabDecomposition slabs = SlabDecomposition::balanced(owner_place, comm.size());
  std::vector<std::uint32_t> own;
  std::vector<std::uint8_t> is_own(all.size(), 0);
  std::vector<std::uint32_t> local(all.size(), kRemovedSphere);
  for (std::uint32_t k = 0; k < all.size(); ++k)
    if (slabs.owner(owner_place[k].x) == comm.rank()) {
      local[k] = static_cast<std::uint32_t>(own.size());
      own.push_back(k);
      is_own[k] = 1;
    }
  ParticleStore mine = all;
  mine.permute(own);  // the rows of `own`, in their order
  w.particles = std::move(mine);
  part->exchange = std::make_unique<SlabExchange>(comm, std::move(slabs), std::move(own));
  if (bodies) keep_own_bodies(whole, is_own, local, *part);
  w.set_exchange(part->exchange.get());
  return part;
}

World unite_world(const World& part, const SlabExchange& exchange) {
  const Communicator& comm = exchange.communicator();
  const std::vector<std::uint32_t>& global_index = exchange.global_index();
  const ParticleStore& p = part.particles;
  const PairTable& pairs = part.pairs;
  const WallContactTable& walls = part.wall_contacts;
  const std::vector<Vec3>& place = part.positions_at_rebuild();
  const bool placed = place.size() == p.size();  // else the next step rebuilds anyway
  // The force rows are there between steps, unless a rebuild is under way.
  const bool forces = pairs.force_on_second.size() == pairs.size();

  ByteWriter sphere_bytes, pair_bytes, wall_bytes;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!exchange.owns(static_cast<std::uint32_t>(i))) continue;
    sphere_bytes.put(sphere_record(p, i, global_index[i]));
    sphere_bytes.put(placed ? place[i] : Vec3{});
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!exchange.owns(pairs.first[k])) continue;  // its first sphere's owner sends it
    pair_bytes.put(PairRowRecord{global_index[pairs.first[k]], global_index[pairs.second[k]], pairs.image[k],
                                 pairs.touching[k], pairs.history.get(k), forces ? pairs.force_on_second[k] : Vec3{},
                                 forces ? pairs.torque_on_first[k] : Vec3{},
                                 forces ? pairs.torque_on_second[k] : Vec3{}});
  }
  for (std::size_t c = 0; c < walls.candidate_count(); ++c) {
    const std::uint32_t slots = walls.slot_start[c + 1] - walls.slot_start[c];
    const std::uint32_t triangles = walls.triangle_start[c + 1] - walls.triangle_start[c];
    wall_bytes.put(CandidateRecord{global_index[walls.sphere[c]], walls.wall[c], slots, triangles});
    for (std::uint32_t t = walls.triangle_start[c]; t < walls.triangle_start[c + 1]; ++t)
      wall_bytes.put(walls.triangles[t]);
    for (std::uint32_t k = walls.slot_start[c]; k < walls.slot_start[c + 1]; ++k)
      wall_bytes.put(SlotRowRecord{walls.feature[k], walls.history[k], walls.force_on_wall[k],
                                   walls.torque_on_sphere[k], walls.moment_on_wall[k], walls.contact_point[k],
                                   walls.normal_stiffness[k]});
  }

  // Every sphere has one owner: the gathered spheres are the whole specimen's, each
  // once, and each rank's run is in ascending global order.
  std::vector<SphereRecord> spheres;
  std::vector<Vec3> places;
  for (const std::vector<char>& bytes : comm.all_gather(sphere_bytes.bytes)) {
    ByteReader in(bytes);
    while (!in.done()) {
      spheres.push_back(in.get<SphereRecord>());
      places.push_back(in.get<Vec3>());
    }
  }
  std::vector<std::uint32_t> order(spheres.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<std::uint32_t>(k);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t x, std::uint32_t y) { return spheres[x].global_index < spheres[y].global_index; });
  std::vector<SphereRecord> sorted(spheres.size());
  std::vector<Vec3> whole_place(spheres.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    sorted[k] = spheres[order[k]];
    whole_place[k] = places[order[k]];
    if (sorted[k].global_index != k)
      throw std::logic_error("the parts of a decomposed specimen do not hold sphere " + std::to_string(k) + " once");
  }
  if (!placed) whole_place.clear();

  std::vector<PairRowRecord> pair_rows;
  for (const std::vector<char>& bytes : comm.all_gather(pair_bytes.bytes)) {
    ByteReader in(bytes);
    while (!in.done()) pair_rows.push_back(in.get<PairRowRecord>());
  }
  std::sort(pair_rows.begin(), pair_rows.end(), [](const PairRowRecord& x, const PairRowRecord& y) {
    return key(x.first, x.second) < key(y.first, y.second);
  });
  PairTable whole_pairs;
  const std::size_t np = pair_rows.size();
  whole_pairs.first.resize(np);
  whole_pairs.second.resize(np);
  whole_pairs.image.resize(np);
  whole_pairs.touching.resize(np);
  whole_pairs.history.resize(np);
  if (forces) {
    whole_pairs.force_on_second.resize(np);
    whole_pairs.torque_on_first.resize(np);
    whole_pairs.torque_on_second.resize(np);
  }
  for (std::size_t k = 0; k < np; ++k) {
    const PairRowRecord& r = pair_rows[k];
    whole_pairs.first[k] = r.first;
    whole_pairs.second[k] = r.second;
    whole_pairs.image[k] = r.image;
    whole_pairs.touching[k] = r.touching;
    whole_pairs.history.set(k, r.history);
    if (forces) {
      whole_pairs.force_on_second[k] = r.force_on_second;
      whole_pairs.torque_on_first[k] = r.torque_on_first;
      whole_pairs.torque_on_second[k] = r.torque_on_second;
    }
  }

  // The candidates, each with its triangles and slots, in (sphere, wall) order.
  struct Candidate {
    CandidateRecord head;
    std::vector<std::uint32_t> triangles;
    std::vector<SlotRowRecord> slots;
  };
  std::vector<Candidate> candidates;
  for (const std::vector<char>& bytes : comm.all_gather(wall_bytes.bytes)) {
    ByteReader in(bytes);
    while (!in.done()) {
      Candidate c{in.get<CandidateRecord>(), {}, {}};
      for (std::uint32_t t = 0; t < c.head.triangles; ++t) c.triangles.push_back(in.get<std::uint32_t>());
      for (std::uint32_t k = 0; k < c.head.slots; ++k) c.slots.push_back(in.get<SlotRowRecord>());
      candidates.push_back(std::move(c));
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return key(x.head.sphere, x.head.wall) < key(y.head.sphere, y.head.wall);
  });
  WallContactTable whole_walls;
  whole_walls.slot_start.push_back(0);
  whole_walls.triangle_start.push_back(0);
  for (const Candidate& c : candidates) {
    whole_walls.sphere.push_back(c.head.sphere);
    whole_walls.wall.push_back(c.head.wall);
    whole_walls.triangles.insert(whole_walls.triangles.end(), c.triangles.begin(), c.triangles.end());
    whole_walls.triangle_start.push_back(static_cast<std::uint32_t>(whole_walls.triangles.size()));
    for (const SlotRowRecord& r : c.slots) {
      whole_walls.feature.push_back(r.feature);
      whole_walls.history.push_back(r.history);
      whole_walls.force_on_wall.push_back(r.force_on_wall);
      whole_walls.torque_on_sphere.push_back(r.torque_on_sphere);
      whole_walls.moment_on_wall.push_back(r.moment_on_wall);
      whole_walls.contact_point.push_back(r.contact_point);
      whole_walls.normal_stiffness.push_back(r.normal_stiffness);
    }
    whole_walls.slot_start.push_back(static_cast<std::uint32_t>(whole_walls.feature.size()));
  }

  // Walls, materials, clock and neighbour bookkeeping are the same on every part.
  World whole = part;
  whole.set_exchange(nullptr);
  whole.replace_rows(sphere_rows(sorted), std::move(whole_pairs), std::move(whole_walls), std::move(whole_place));
  if (exchange.has_bodies()) {
    // Each body from the rank that owns it, in the whole specimen's order; a member's
    // index in the whole is its global index.
    const Clumps& c = part.clumps;
    ByteWriter body_bytes;
    for (std::size_t b = 0; b < c.size(); ++b)
      put_body(body_bytes, travelling_body(c, b, exchange.global_body()[b], &global_index));
    std::vector<TravellingBody> bodies;
    for (const std::vector<char>& bytes : comm.all_gather(body_bytes.bytes)) {
      ByteReader in(bytes);
      while (!in.done()) bodies.push_back(get_body(in));
    }
    std::sort(bodies.begin(), bodies.end(),
              [](const TravellingBody& x, const TravellingBody& y) { return x.head.global_body < y.head.global_body; });
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].head.global_body != b)
        throw std::logic_error("the parts of a decomposed specimen do not hold clump " + std::to_string(b) + " once");
    fill_bodies(whole.clumps, bodies, sorted.size(), [](std::uint32_t g) { return g; });
  }
  return whole;
}

}  // namespace sandwall

#endif  // SANDWALL_HAVE_MPI
