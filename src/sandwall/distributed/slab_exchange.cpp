#include "sandwall/distributed/slab_exchange.hpp"

#if SANDWALL_HAVE_MPI

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "sandwall/core/error.hpp"
#include "sandwall/core/fnv_hash.hpp"
#include "sandwall/distributed/rank_records.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {
namespace {

using namespace rank_records;

// A pair's persistent part: which spheres, and its history.
struct PairRecord {
  std::uint32_t first, second;  // global indices, first < second
  std::uint8_t image, touching;
  ContactHistory history;
};

// One slot of a sphere's wall candidate.
struct WallSlotRecord {
  std::uint32_t sphere, wall;  // global index of the sphere
  std::uint32_t slot, slots;   // this slot's place among the candidate's, and their number
  std::uint32_t feature;
  ContactHistory history;
};

// One attached slot's share of a wall's resultants (World::gather_wall_forces).
struct WallShareRecord {
  std::uint32_t sphere, wall;
  Vec3 force, moment;
  double stiffness;
};

constexpr char kSpheres = 's', kPairs = 'p', kWallSlots = 'w', kBodies = 'b';

// A sphere as it arrives at a rebuild, with the x of its place of ownership.
struct Arrival {
  SphereRecord sphere;
  double owner_x;
};

}  // namespace

SlabExchange::SlabExchange(const Communicator& comm, SlabDecomposition slabs, std::vector<std::uint32_t> global_index)
    : comm_(comm),
      slabs_(std::move(slabs)),
      global_index_(std::move(global_index)),
      ghost_(global_index_.size(), 0),
      send_list_(comm.size()),
      receive_list_(comm.size()),
      send_buffer_(comm.size()),
      receive_buffer_(comm.size()) {
  if (slabs_.parts() != comm.size())
    throw InputError("the decomposition has " + std::to_string(slabs_.parts()) + " slabs for " +
                     std::to_string(comm.size()) + " ranks");
}

SlabExchange::SlabExchange(const Communicator& comm, SlabDecomposition slabs, std::vector<std::uint32_t> global_index,
                           const std::vector<Vec3>& place, const std::vector<Vec3>& owner_place, double halo)
    : SlabExchange(comm, std::move(slabs), std::move(global_index)) {
  halo_ = halo;
  take_places(place, owner_place);
}

void SlabExchange::set_bodies(std::vector<std::uint32_t> global_body) {
  bodies_ = true;
  global_body_ = std::move(global_body);
}

void SlabExchange::take_places(const std::vector<Vec3>& place, const std::vector<Vec3>& owner_place) {
  const int me = comm_.rank();
  ghost_.resize(place.size());
  for (auto& list : send_list_) list.clear();
  for (auto& list : receive_list_) list.clear();
  std::vector<int> holders;
  for (std::size_t k = 0; k < place.size(); ++k) {
    const int owner = slabs_.owner(owner_place[k].x);
    ghost_[k] = owner != me;
    const auto local = static_cast<std::uint32_t>(k);
    if (ghost_[k]) {
      receive_list_[owner].push_back(local);
    } else {
      // The ranks that hold it as a ghost: the same place and halo give them there
      // (its owner among them: a member lies within the halo's reach of its body's place).
      slabs_.holders(place[k].x, halo_, holders);
      for (int d : holders)
        if (d != me) send_list_[d].push_back(local);
    }
  }
}

std::size_t SlabExchange::ghost_count() const {
  return static_cast<std::size_t>(std::count(ghost_.begin(), ghost_.end(), std::uint8_t{1}));
}

void SlabExchange::redistribute(World& world) {
  const ParticleStore& p = world.particles;
  const std::size_t n = p.size();
  const int ranks = comm_.size();
  double own_r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (!ghost_[i]) own_r_max = std::max(own_r_max, p.radius[i]);
  // Every partner a neighbour list can give one of a slab's spheres lies within
  // R_i + R_j + skin ≤ 2·R_max + skin of the sphere, and a member of a body the slab
  // owns within the reach of its body's place of the slab.
  const Clumps& clumps = world.clumps;
  const double reach = bodies_ ? comm_.max(member_reach(clumps, p.position)) : 0.0;
  halo_ = 2.0 * comm_.max(own_r_max) + world.skin() + reach;

  // Ownership by position now (a member's by its body's first member's); ghosts hold
  // their owners' positions, and take their owners' places of ownership, so every
  // rank finds the same owner for a sphere.
  std::vector<double> owner_x(n);
  if (bodies_) {
    const std::vector<Vec3> owner_place = owner_places(clumps, p.position);
    for (std::size_t i = 0; i < n; ++i) owner_x[i] = owner_place[i].x;
    send_to_ghosts(owner_x);
  } else {
    for (std::size_t i = 0; i < n; ++i) owner_x[i] = p.position[i].x;
  }
  std::vector<int> new_owner(n);
  for (std::size_t i = 0; i < n; ++i) new_owner[i] = slabs_.owner(owner_x[i]);

  std::vector<ByteWriter> out(ranks);
  std::vector<int> holders;
  for (std::size_t i = 0; i < n; ++i) {
    if (ghost_[i]) continue;
    const SphereRecord r = sphere_record(p, i, global_index_[i]);
    slabs_.holders(p.position[i].x, halo_, holders);
    for (int d : holders) {
      out[d].put(kSpheres);
      out[d].put(r);
      out[d].put(owner_x[i]);
    }
  }
  // A body goes, whole, to the rank that owns its members.
  for (std::size_t b = 0; b < clumps.size(); ++b) {
    const int d = new_owner[clumps.member[clumps.member_start[b]]];
    out[d].put(kBodies);
    put_body(out[d], travelling_body(clumps, b, global_body_[b], &global_index_));
  }
  // A pair's history is exact on the rank owning its first sphere, which lists every
  // pair of its spheres; it goes to the ranks that will own either sphere, the only
  // ones that list the pair after this rebuild.
  const PairTable& pairs = world.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t a = pairs.first[k], b = pairs.second[k];
    if (ghost_[a]) continue;
    const PairRecord r{global_index_[a], global_index_[b], pairs.image[k], pairs.touching[k], pairs.history.get(k)};
    out[new_owner[a]].put(kPairs);
    out[new_owner[a]].put(r);
    if (new_owner[b] != new_owner[a]) {
      out[new_owner[b]].put(kPairs);
      out[new_owner[b]].put(r);
    }
  }
  // Wall candidates are listed for a rank's own spheres only: they go with the sphere.
  const WallContactTable& walls = world.wall_contacts;
  for (std::size_t c = 0; c < walls.candidate_count(); ++c) {
    const std::uint32_t s = walls.sphere[c];
    const std::uint32_t slots = walls.slot_start[c + 1] - walls.slot_start[c];
    for (std::uint32_t k = 0; k < slots; ++k) {
      const std::uint32_t slot = walls.slot_start[c] + k;
      const WallSlotRecord r{global_index_[s], walls.wall[c], k, slots, walls.feature[slot], walls.history[slot]};
      out[new_owner[s]].put(kWallSlots);
      out[new_owner[s]].put(r);
    }
  }

  std::vector<std::vector<char>> send(ranks);
  for (int d = 0; d < ranks; ++d) send[d] = std::move(out[d].bytes);
  const std::vector<std::vector<char>> received = comm_.all_to_all(send);
  std::vector<Arrival> arrivals;
  std::vector<PairRecord> pair_records;
  std::vector<WallSlotRecord> slot_records;
  std::vector<TravellingBody> bodies;
  for (const std::vector<char>& bytes : received) {
    ByteReader in(bytes);
    while (!in.done()) {
      const char kind = in.get<char>();
      if (kind == kSpheres) {
        const SphereRecord r = in.get<SphereRecord>();
        arrivals.push_back({r, in.get<double>()});
      } else if (kind == kPairs) {
        pair_records.push_back(in.get<PairRecord>());
      } else if (kind == kBodies) {
        bodies.push_back(get_body(in));
      } else {
        slot_records.push_back(in.get<WallSlotRecord>());
      }
    }
  }

  // The new local order: the whole specimen's.
  std::sort(arrivals.begin(), arrivals.end(),
            [](const Arrival& x, const Arrival& y) { return x.sphere.global_index < y.sphere.global_index; });
  const std::size_t m = arrivals.size();
  global_index_.resize(m);
  std::vector<SphereRecord> spheres(m);
  std::vector<Vec3> owner_place(m);
  for (std::size_t k = 0; k < m; ++k) {
    spheres[k] = arrivals[k].sphere;
    global_index_[k] = spheres[k].global_index;
    owner_place[k] = {arrivals[k].owner_x, 0.0, 0.0};
  }
  world.particles = sphere_rows(spheres);
  // Every sphere's owner from its place now, as its sender found it.
  take_places(world.particles.position, owner_place);

  const auto local_index = [&](std::uint32_t global) -> std::uint32_t {
    const auto it = std::lower_bound(global_index_.begin(), global_index_.end(), global);
    return it != global_index_.end() && *it == global ? static_cast<std::uint32_t>(it - global_index_.begin())
                                                      : kRemovedSphere;
  };

  // The bodies this rank owns now, in the whole specimen's order, their members its own.
  if (bodies_) {
    std::sort(bodies.begin(), bodies.end(),
              [](const TravellingBody& x, const TravellingBody& y) { return x.head.global_body < y.head.global_body; });
    fill_bodies(world.clumps, bodies, m, local_index);
    global_body_.resize(bodies.size());
    for (std::size_t b = 0; b < bodies.size(); ++b) global_body_[b] = bodies[b].head.global_body;
    for (std::uint32_t i : world.clumps.member)
      if (ghost_[i]) throw std::logic_error("a clump's member is not owned with its body");
  }

  // The old pair table, in the new local indices, for the rebuild to merge with: a
  // pair whose spheres are not both here is too far apart to be listed again.
  struct Row {
    std::uint64_t key;
    const PairRecord* record;
  };
  std::vector<Row> rows;
  rows.reserve(pair_records.size());
  for (const PairRecord& r : pair_records) {
    const std::uint32_t a = local_index(r.first), b = local_index(r.second);
    if (a != kRemovedSphere && b != kRemovedSphere) rows.push_back({key(a, b), &r});
  }
  std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.key < y.key; });
  PairTable old;
  old.first.resize(rows.size());
  old.second.resize(rows.size());
  old.image.resize(rows.size());
  old.touching.resize(rows.size());
  old.history.resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    old.first[k] = static_cast<std::uint32_t>(rows[k].key >> 32);
    old.second[k] = static_cast<std::uint32_t>(rows[k].key & 0xffffffffu);
    old.image[k] = rows[k].record->image;
    old.touching[k] = rows[k].record->touching;
    old.history.set(k, rows[k].record->history);
  }
  old.spare_column = std::move(world.pairs.spare_column);
  world.pairs = std::move(old);

  // The old wall table likewise, sorted by (sphere, wall), slots in their order.
  std::sort(slot_records.begin(), slot_records.end(), [](const WallSlotRecord& x, const WallSlotRecord& y) {
    return key(x.sphere, x.wall) != key(y.sphere, y.wall) ? key(x.sphere, x.wall) < key(y.sphere, y.wall)
                                                          : x.slot < y.slot;
  });
  WallContactTable old_walls;
  old_walls.slot_start.push_back(0);
  for (const WallSlotRecord& r : slot_records) {
    if (r.slot == 0) {
      old_walls.sphere.push_back(local_index(r.sphere));
      old_walls.wall.push_back(r.wall);
      old_walls.slot_start.push_back(old_walls.slot_start.back());
    }
    old_walls.feature.push_back(r.feature);
    old_walls.history.push_back(r.history);
    ++old_walls.slot_start.back();
  }
  world.wall_contacts = std::move(old_walls);
}

void SlabExchange::send_to_ghosts(std::vector<double>& value) {
  const int ranks = comm_.size();
  for (int d = 0; d < ranks; ++d) {
    send_buffer_[d].resize(send_list_[d].size() * sizeof(double));
    char* at = send_buffer_[d].data();
    for (std::uint32_t i : send_list_[d]) {
      std::memcpy(at, &value[i], sizeof(double));
      at += sizeof(double);
    }
    receive_buffer_[d].resize(receive_list_[d].size() * sizeof(double));
  }
  comm_.exchange(send_buffer_, receive_buffer_);
  for (int d = 0; d < ranks; ++d) {
    const char* at = receive_buffer_[d].data();
    for (std::uint32_t i : receive_list_[d]) {
      std::memcpy(&value[i], at, sizeof(double));
      at += sizeof(double);
    }
  }
}

void SlabExchange::update_ghost_radii(World& world) {
  ParticleStore& p = world.particles;
  std::vector<double> radius = p.radius;
  send_to_ghosts(radius);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (ghost_[i]) p.set_radius(i, radius[i], world.materials[p.material[i]].density);
}

void SlabExchange::update_ghosts(World& world) {
  ParticleStore& p = world.particles;
  const int ranks = comm_.size();
  constexpr std::size_t kGhostBytes = 3 * sizeof(Vec3);
  ghost_bytes_sent_ = 0;
  for (int d = 0; d < ranks; ++d) {
    std::vector<char>& buffer = send_buffer_[d];
    buffer.resize(send_list_[d].size() * kGhostBytes);
    char* at = buffer.data();
    for (std::uint32_t i : send_list_[d]) {
      for (const Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]}) {
        std::memcpy(at, v, sizeof(Vec3));
        at += sizeof(Vec3);
      }
    }
    ghost_bytes_sent_ += buffer.size();
    receive_buffer_[d].resize(receive_list_[d].size() * kGhostBytes);
  }
  comm_.exchange(send_buffer_, receive_buffer_);
  for (int d = 0; d < ranks; ++d) {
    const char* at = receive_buffer_[d].data();
    for (std::uint32_t i : receive_list_[d]) {
      for (Vec3* v : {&p.position[i], &p.velocity[i], &p.angular_velocity[i]}) {
        std::memcpy(v, at, sizeof(Vec3));
        at += sizeof(Vec3);
      }
    }
  }
}

void SlabExchange::sum_walls(World& world) {
  // Every attached slot of every rank, summed in the whole specimen's candidate
  // order, (sphere, wall), as World::gather_wall_forces sums them in one process.
  const WallContactTable& w = world.wall_contacts;
  ByteWriter out;
  for (std::size_t c = 0; c < w.candidate_count(); ++c)
    for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot) {
      if (w.feature[slot] == kNoFeature) continue;
      out.put(WallShareRecord{global_index_[w.sphere[c]], w.wall[c], w.force_on_wall[slot], w.moment_on_wall[slot],
                              w.normal_stiffness[slot]});
    }
  // Each rank's shares arrive in its candidate order, and a candidate comes from the
  // one rank owning its sphere: merging the ranks' runs gives the whole order.
  std::vector<WallShareRecord> shares;
  const auto before = [](const WallShareRecord& x, const WallShareRecord& y) {
    return key(x.sphere, x.wall) < key(y.sphere, y.wall);
  };
  wall_bytes_gathered_ = 0;
  for (const std::vector<char>& bytes : comm_.all_gather(out.bytes)) {
    wall_bytes_gathered_ += bytes.size();
    const auto run_start = static_cast<std::ptrdiff_t>(shares.size());
    ByteReader in(bytes);
    while (!in.done()) shares.push_back(in.get<WallShareRecord>());
    std::inplace_merge(shares.begin(), shares.begin() + run_start, shares.end(), before);
  }
  for (Wall& wall : world.walls) {
    wall.force = Vec3{};
    wall.moment = Vec3{};
    wall.stiffness = 0.0;
    wall.contact_count = 0;
  }
  for (const WallShareRecord& s : shares) {
    Wall& wall = world.walls[s.wall];
    wall.force += s.force;
    wall.moment += s.moment;
    wall.stiffness += s.stiffness;
    ++wall.contact_count;
  }
}

std::uint64_t SlabExchange::state_hash(const World& world) const {
  struct Row {
    std::uint32_t global_index;
    Vec3 position, velocity, angular_velocity, rotation;
  };
  const ParticleStore& p = world.particles;
  ByteWriter out;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!ghost_[i]) out.put(Row{global_index_[i], p.position[i], p.velocity[i], p.angular_velocity[i], p.rotation[i]});
  std::vector<Row> rows;
  for (const std::vector<char>& bytes : comm_.all_gather(out.bytes)) {
    ByteReader in(bytes);
    while (!in.done()) rows.push_back(in.get<Row>());
  }
  std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.global_index < y.global_index; });
  // The arrays one after another, as World::state_hash() reads them.
  std::uint64_t h = kFnvOffsetBasis;
  for (const Row& r : rows) fnv1a_bytes(h, &r.position, sizeof(Vec3));
  for (const Row& r : rows) fnv1a_bytes(h, &r.velocity, sizeof(Vec3));
  for (const Row& r : rows) fnv1a_bytes(h, &r.angular_velocity, sizeof(Vec3));
  for (const Row& r : rows) fnv1a_bytes(h, &r.rotation, sizeof(Vec3));
  for (const Wall& w : world.walls) {
    fnv1a_bytes(h, &w.translation, sizeof(Vec3));
    fnv1a_bytes(h, &w.force, sizeof(Vec3));
  }
  if (!bodies_) return h;
  struct BodyRow {
    std::uint32_t global_body;
    Vec3 angular_momentum;
    Quaternion orientation;
  };
  const Clumps& c = world.clumps;
  ByteWriter body_out;
  for (std::size_t b = 0; b < c.size(); ++b)
    body_out.put(BodyRow{global_body_[b], c.angular_momentum[b], c.orientation[b]});
  std::vector<BodyRow> bodies;
  for (const std::vector<char>& bytes : comm_.all_gather(body_out.bytes)) {
    ByteReader in(bytes);
    while (!in.done()) bodies.push_back(in.get<BodyRow>());
  }
  std::sort(bodies.begin(), bodies.end(),
            [](const BodyRow& x, const BodyRow& y) { return x.global_body < y.global_body; });
  for (const BodyRow& r : bodies) fnv1a_bytes(h, &r.angular_momentum, sizeof(Vec3));
  for (const BodyRow& r : bodies) fnv1a_bytes(h, &r.orientation, sizeof(Quaternion));
  return h;
}

double SlabExchange::sum_in_order(std::vector<OrderedTerm> terms) {
  static_assert(sizeof(OrderedTerm) == 3 * sizeof(std::uint64_t));  // no padding travels
  ByteWriter out;
  out.bytes.resize(terms.size() * sizeof(OrderedTerm));
  if (!terms.empty()) std::memcpy(out.bytes.data(), terms.data(), out.bytes.size());
  terms.clear();
  for (const std::vector<char>& bytes : comm_.all_gather(out.bytes)) {
    ByteReader in(bytes);
    while (!in.done()) terms.push_back(in.get<OrderedTerm>());
  }
  std::sort(terms.begin(), terms.end(), [](const OrderedTerm& x, const OrderedTerm& y) { return x.key < y.key; });
  double sum = 0.0;
  for (const OrderedTerm& t : terms) sum += t.value;
  return sum;
}

std::vector<double> SlabExchange::work_by_rank() const {
  ByteWriter out;
  out.put(work_seconds_);
  std::vector<double> work;
  for (const std::vector<char>& bytes : comm_.all_gather(out.bytes)) work.push_back(ByteReader(bytes).get<double>());
  return work;
}

std::uint64_t SlabExchange::neighbor_pairs(const World& world) const {
  std::uint64_t count = 0;
  for (std::uint32_t a : world.pairs.first) count += ghost_[a] ? 0 : 1;
  return comm_.sum(count);
}

std::uint64_t SlabExchange::touching_pairs(const World& world) const {
  std::uint64_t count = 0;
  for (std::size_t k = 0; k < world.pairs.size(); ++k)
    count += !ghost_[world.pairs.first[k]] && world.pairs.touching[k] ? 1 : 0;
  return comm_.sum(count);
}

}  // namespace sandwall

#endif  // SANDWALL_HAVE_MPI
