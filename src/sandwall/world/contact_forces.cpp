// Stages 2 and 3 of World::step(): the contact force passes and the sums of the
// forces, each over a range of rows so that World::advance_spheres() can hand the
// ranges to threads (world/sphere_team.cpp). Every sphere's sum is taken in ascending
// contact order — the pairs in which it is second, then those in which it is first
// (the table's order), then its walls — and every wall's in candidate order, so the
// sums, and therefore every bit of the trajectory, are the same for any number of
// threads. The pair pass adds each contact's forces to its two spheres as it goes
// (rows are in that same order), except to the spheres marked gathered: pairs of two
// threads' ranges touch those, and they sum their rows once every range is done.
#include <fmt/core.h>

#include <algorithm>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/core/lanes.hpp"
#include "sandwall/walls/mesh_contact.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {
namespace {

using HistoryLanes = BasicContactHistory<LaneReal, Vec3Lanes>;

// A slot without history (NoTangential, NoRolling, NoTwisting) never changes its
// column, which stays zero from the rebuild on: the force pass neither reads nor
// writes it (8–24 bytes a pair each way) and reads zeros in its place.
template <class Law>
SANDWALL_LANE_INLINE HistoryLanes load_history_lanes(const HistoryColumns& c, std::size_t p) {
  HistoryLanes h{};
  if constexpr (Law::TangentialSlot::has_history) h.shear_force = load_lanes(c.shear_force, p);
  if constexpr (Law::RollingSlot::has_history) h.rolling_moment = load_lanes(c.rolling_moment, p);
  if constexpr (Law::TwistingSlot::has_history) h.twisting_moment = load_lanes(c.twisting_moment.data(), p);
  h.previous_normal = load_lanes(c.previous_normal, p);
  return h;
}

template <class Law>
ContactHistory load_history(const HistoryColumns& c, std::size_t p) {
  ContactHistory h{};
  if constexpr (Law::TangentialSlot::has_history) h.shear_force = c.shear_force.get(p);
  if constexpr (Law::RollingSlot::has_history) h.rolling_moment = c.rolling_moment.get(p);
  if constexpr (Law::TwistingSlot::has_history) h.twisting_moment = c.twisting_moment[p];
  h.previous_normal = c.previous_normal.get(p);
  return h;
}

template <class Law>
void store_history(HistoryColumns& c, std::size_t p, const ContactHistory& h) {
  if constexpr (Law::TangentialSlot::has_history) c.shear_force.set(p, h.shear_force);
  if constexpr (Law::RollingSlot::has_history) c.rolling_moment.set(p, h.rolling_moment);
  if constexpr (Law::TwistingSlot::has_history) c.twisting_moment[p] = h.twisting_moment;
  c.previous_normal.set(p, h.previous_normal);
}

template <class V>
struct PairForces {
  V force_on_second, torque_on_first, torque_on_second;
};

// Where the pair pass adds the forces: the spheres' sums, started at m·g and zero
// (World::start_force_sums), but not those of the spheres marked in `gathered`
// (null: none), which another thread's pairs touch as well.
struct SumTargets {
  Vec3* force;
  Vec3* torque;
  const std::uint8_t* gathered;
  bool takes(std::uint32_t s) const { return gathered == nullptr || gathered[s] == 0; }
};

// A touching contact's forces added to its spheres: −F and T_A to A, F and T_B to B,
// the values and the order of the rows the gather would read. A row of a contact
// apart is zero and adds nothing: a sum starts at m·g or +0, and adding +0 changes
// no sum but −0, which no sum of those can be.
inline void add_pair(const SumTargets& sums, std::uint32_t a, std::uint32_t b, const Vec3& force_on_second,
                     const Vec3& torque_on_first, const Vec3& torque_on_second) {
  if (sums.takes(a)) {
    sums.force[a] -= force_on_second;
    sums.torque[a] += torque_on_first;
  }
  if (sums.takes(b)) {
    sums.force[b] += force_on_second;
    sums.torque[b] += torque_on_second;
  }
}

// A touching sphere–sphere contact (docs/physics.md "Sphere–sphere contact"): kinematics,
// law, and the torques on both spheres. `d` = x_B(image) − x_A, |d|² = dist2. Generic
// over one contact (double, Vec3) or kLanes contacts (LaneReal, Vec3Lanes).
template <class Law, class R, class V>
SANDWALL_LANE_INLINE PairForces<V> touching_pair(const Law& law, const V& pa, const V& d, const R& dist2, const R& ra,
                                                 const R& rb, const V& va, const V& vb, const V& wa, const V& wb,
                                                 BasicContactHistory<R, V>& h, double dt) {
  using std::sqrt;
  const R reach = ra + rb;
  const R dist = sqrt(dist2);
  BasicContactKinematics<R, V> k;
  k.normal = (1.0 / dist) * d;
  k.overlap = reach - dist;
  const R arm_a = ra - 0.5 * k.overlap;  // |x_c − x_A|
  const R arm_b = rb - 0.5 * k.overlap;  // |x_c − x_B|
  k.contact_point = pa + arm_a * k.normal;
  // v_rel = (v_B + ω_B × (x_c − x_B)) − (v_A + ω_A × (x_c − x_A)), x_c − x_B = −arm_b·n.
  const V v_rel = vb - va - cross(arm_b * wb + arm_a * wa, k.normal);
  k.tangential_velocity = tangential_part(v_rel, k.normal);
  k.relative_spin = wb - wa;
  k.mean_normal_spin = 0.5 * dot(wa + wb, k.normal);
  k.effective_radius = ra * rb / reach;
  k.radius_product = ra * rb;
  k.rolling_lever = Law::RollingSlot::lever(law.rolling, ra, rb);

  const BasicContactResponse<R, V> r = law.apply(k, h, dt);
  const V n_cross_f = cross(k.normal, r.force_on_b);
  // Torque on B: (x_c − x_B) × F + M = −arm_b·(n × F) + M; on A: −arm_a·(n × F) − M.
  return {r.force_on_b, -arm_a * n_cross_f - r.moment_on_b, r.moment_on_b - arm_b * n_cross_f};
}

// One sphere–sphere row of the pair table.
template <class Law>
inline void pair_contact(const Law& law, std::size_t p, PairTable& t, const ParticleStore& s, double dt,
                         const SumTargets* sums) {
  const std::uint32_t a = t.first[p], b = t.second[p];
  const Vec3 d = s.position[b] + t.shift(p) - s.position[a];
  const double ra = s.radius[a], rb = s.radius[b];
  const double dist2 = norm2(d);
  const double reach = ra + rb;
  if (dist2 >= reach * reach) {
    // Separated: no force, and the history is deleted (docs/physics.md).
    if (t.touching[p]) {
      t.touching[p] = 0;
      t.history.set(p, ContactHistory{});
      t.force_on_second[p] = Vec3{};
      t.torque_on_first[p] = Vec3{};
      t.torque_on_second[p] = Vec3{};
    }
    return;
  }
  t.touching[p] = 1;
  ContactHistory h = load_history<Law>(t.history, p);
  const PairForces<Vec3> f = touching_pair(law, s.position[a], d, dist2, ra, rb, s.velocity[a], s.velocity[b],
                                           s.angular_velocity[a], s.angular_velocity[b], h, dt);
  store_history<Law>(t.history, p, h);
  t.force_on_second[p] = f.force_on_second;
  t.torque_on_first[p] = f.torque_on_first;
  t.torque_on_second[p] = f.torque_on_second;
  if (sums != nullptr) add_pair(*sums, a, b, f.force_on_second, f.torque_on_first, f.torque_on_second);
}

// Whether every pair of rows [p, p + kLanes) has its second sphere in the first's own
// image (no periodic shift).
SANDWALL_LANE_INLINE bool same_image_block(const PairTable& t, std::size_t p) {
  bool same = true;
  for (std::size_t i = 0; i < kLanes; ++i) same &= t.image[p + i] == kSameImage;
  return same;
}

// Rows [p, p + kLanes) of the pair table at once: the same arithmetic as
// pair_contact, lane by lane. A row written is either a touching contact's new
// state or, for a contact that has just separated, zeros; the history of rows apart
// before and after is left as it is, exactly as pair_contact leaves it, and their
// force rows are rewritten with the zeros they hold.
template <class Law>
inline void pair_contacts_lanes(const Law& law, std::size_t p, PairTable& t, const ParticleStore& s, double dt,
                                bool stream, const SumTargets* sums) {
  const std::uint32_t* a = t.first.data() + p;
  const std::uint32_t* b = t.second.data() + p;
  const Vec3Lanes pa = gather_lanes(s.position, a);
  // Without periodic axes every shift is zero, and so in a block of pairs all in the
  // same image (most of a periodic box's): adding zero lanes gives the same bits as
  // gathering them from the image table, without the gather.
  const Vec3Lanes shift =
      t.periodic && !same_image_block(t, p) ? gather_lanes(t.image_shifts.data(), t.image.data() + p) : Vec3Lanes{};
  const Vec3Lanes d = gather_lanes(s.position, b) + shift - pa;
  const LaneReal ra = gather_lanes(s.radius, a), rb = gather_lanes(s.radius, b);
  const LaneReal dist2 = norm2(d);
  const LaneReal reach = ra + rb;
  const LaneMask touching = !(dist2 >= reach * reach);
  const LaneMask was_touching = LaneReal([&](auto i) { return double(t.touching[p + i]); }) != 0.0;
  const LaneMask written = touching || was_touching;
  if (stdx::none_of(written)) return;
  for (std::size_t i = 0; i < kLanes; ++i) t.touching[p + i] = touching[i] ? 1 : 0;

  HistoryLanes h = load_history_lanes<Law>(t.history, p);
  PairForces<Vec3Lanes> f;
  if (stdx::any_of(touching))
    f = touching_pair(law, pa, d, dist2, ra, rb, gather_lanes(s.velocity, a), gather_lanes(s.velocity, b),
                      gather_lanes(s.angular_velocity, a), gather_lanes(s.angular_velocity, b), h, dt);
  const Vec3Lanes zero{};
  const auto store = [&](const Vec3Lanes& v, Vec3Columns& column) __attribute__((always_inline)) {
    const Vec3Lanes value = select(touching, v, zero);
    stdx::where(written, value.x).copy_to(column.x.data() + p, stdx::element_aligned);
    stdx::where(written, value.y).copy_to(column.y.data() + p, stdx::element_aligned);
    stdx::where(written, value.z).copy_to(column.z.data() + p, stdx::element_aligned);
  };
  if constexpr (Law::TangentialSlot::has_history) store(h.shear_force, t.history.shear_force);
  if constexpr (Law::RollingSlot::has_history) store(h.rolling_moment, t.history.rolling_moment);
  store(h.previous_normal, t.history.previous_normal);
  if constexpr (Law::TwistingSlot::has_history)
    stdx::where(written, select(touching, h.twisting_moment, LaneReal(0.0)))
        .copy_to(t.history.twisting_moment.data() + p, stdx::element_aligned);
  // The force rows: all kLanes written, since a row apart before and after already
  // holds the zeros written here.
  const auto store_force_rows = [&](const Vec3Lanes& v, Vec3* rows) __attribute__((always_inline)) {
    if (stream)
      stream_rows(select(touching, v, zero), rows);
    else
      store_rows(select(touching, v, zero), rows);
  };
  store_force_rows(f.force_on_second, t.force_on_second.data() + p);
  store_force_rows(f.torque_on_first, t.torque_on_first.data() + p);
  store_force_rows(f.torque_on_second, t.torque_on_second.data() + p);
  if (sums == nullptr || stdx::none_of(touching)) return;
  // One lane after the other: a sphere twice in a block gets its two terms in row order.
  alignas(kCacheLine) Vec3 force_on_second[kLanes], torque_on_first[kLanes], torque_on_second[kLanes];
  store_rows(f.force_on_second, force_on_second);
  store_rows(f.torque_on_first, torque_on_first);
  store_rows(f.torque_on_second, torque_on_second);
  for (std::size_t i = 0; i < kLanes; ++i)
    if (touching[i]) add_pair(*sums, a[i], b[i], force_on_second[i], torque_on_first[i], torque_on_second[i]);
}

// What the block of rows [q, q + kLanes) will read and add to, requested ahead of it
// (docs/performance.md "The large-N step"): the second spheres' states are reads at
// indices, which the hardware prefetchers — following streams — do not foresee, and
// beyond the caches each waited a memory latency; the history columns are nine
// streams of their own, more than the prefetchers follow at once.
SANDWALL_LANE_INLINE void prefetch_block(const PairTable& t, const ParticleStore& s, const SumTargets& sums,
                                         std::size_t q) {
  constexpr int kRead = 0, kWrite = 1;
  __builtin_prefetch(t.first.data() + q, kRead);
  __builtin_prefetch(t.second.data() + q, kRead);
  __builtin_prefetch(t.touching.data() + q, kWrite);
  for (const Vec3Columns* c : {&t.history.shear_force, &t.history.rolling_moment, &t.history.previous_normal}) {
    __builtin_prefetch(c->x.data() + q, kWrite);
    __builtin_prefetch(c->y.data() + q, kWrite);
    __builtin_prefetch(c->z.data() + q, kWrite);
  }
  for (std::size_t i = 0; i < kLanes; ++i) {
    const std::uint32_t b = t.second[q + i];
    __builtin_prefetch(&s.position[b], kRead);
    __builtin_prefetch(&s.velocity[b], kRead);
    __builtin_prefetch(&s.angular_velocity[b], kRead);
    __builtin_prefetch(&s.radius[b], kRead);
    __builtin_prefetch(&sums.force[b], kWrite);
    __builtin_prefetch(&sums.torque[b], kWrite);
    if (sums.gathered != nullptr) __builtin_prefetch(&sums.gathered[b], kRead);
  }
}

// How far ahead prefetch_block runs: 64 rows, 8 lane blocks of 8, ~2 µs of the pass
// at 10⁶ spheres — a few memory latencies —, the lines requested over that distance
// (~30 kB) well within the L1 and L2. 16 to 128 measured the same within 5 %.
constexpr std::size_t kPrefetchRows = 64;

// The wall stands in as a sphere of radius k·R (docs/physics.md "Sphere–wall contact").
struct WallRadii {
  double effective_radius, radius_product, rolling_lever;
};
template <class Law>
inline WallRadii wall_radii(const Law& law, double r, const WallSurface& w) {
  if (w.infinite_radius) return {r, r * r, r};
  const double rw = w.radius_ratio * r;
  return {r * rw / (r + rw), r * rw, Law::RollingSlot::lever(law.rolling, r, rw)};
}

// One contact of sphere `s` with a wall at `closest` (world frame); writes slot `slot`.
template <class Law>
inline void wall_contact(const Law& law, std::size_t slot, WallContactTable& t, const ParticleStore& ps,
                         std::uint32_t s, const Wall& wall, const Vec3& normal, double distance, double dt) {
  const double r = ps.radius[s];
  const WallRadii radii = wall_radii(law, r, wall.surface);
  ContactKinematics k;
  k.normal = normal;  // from the sphere (A) towards the wall (B)
  k.overlap = r - distance;
  const double arm = r - 0.5 * k.overlap;
  k.contact_point = ps.position[s] + arm * normal;
  const Vec3& w = ps.angular_velocity[s];
  const Vec3 v_rel = wall.velocity - ps.velocity[s] - arm * cross(w, normal);
  k.tangential_velocity = tangential_part(v_rel, normal);
  k.relative_spin = -w;
  k.mean_normal_spin = 0.5 * dot(w, normal);
  k.effective_radius = radii.effective_radius;
  k.radius_product = radii.radius_product;
  k.rolling_lever = radii.rolling_lever;

  const ContactResponse resp = law.apply(k, t.history[slot], dt);
  t.force_on_wall[slot] = resp.force_on_b;
  // Torque on the sphere (A): (x_c − x_A) × (−F) − M = −arm·(n × F) − M.
  t.torque_on_sphere[slot] = -arm * cross(normal, resp.force_on_b) - resp.moment_on_b;
  t.moment_on_wall[slot] =
      cross(k.contact_point - (wall.moment_reference + wall.translation), resp.force_on_b) + resp.moment_on_b;
  t.contact_point[slot] = k.contact_point;
  t.normal_stiffness[slot] = resp.normal_stiffness;
}

inline void clear_slot(WallContactTable& t, std::size_t slot) {
  t.feature[slot] = kNoFeature;
  t.history[slot] = ContactHistory{};
  t.force_on_wall[slot] = Vec3{};
  t.torque_on_sphere[slot] = Vec3{};
  t.moment_on_wall[slot] = Vec3{};
  t.normal_stiffness[slot] = 0.0;
}

// A new mesh contact continues the history of a vanished one of the same sphere and
// wall when their normals agree within ~18°: the contact moved from one feature to
// the next (face → edge → face over a ridge, or across a triangle boundary of a flat
// tiling) and its shear force must not be forgotten.
constexpr double kHistoryTransferCosine = 0.95;

}  // namespace

bool World::stream_force_rows() const {
  switch (settings.force_row_stores) {
    case ForceRowStores::cached:
      return false;
    case ForceRowStores::streamed:
      return true;
    case ForceRowStores::automatic:
      break;
  }
  // A step that sums in the pair pass reads the rows back only for the gathered spheres.
  return sums_in_pair_pass() || pairs.size() * 3 * sizeof(Vec3) > kStreamedForceRowBytes;
}

void World::compute_pair_forces(std::size_t begin, std::size_t end, bool sum) {
  const double dt = dt_;
  const SumTargets targets{particles.force.data(), particles.torque.data(),
                           gathered_.empty() ? nullptr : gathered_.data()};
  const SumTargets* sums = sum ? &targets : nullptr;
  if (uniform_pair_law_) {
    std::visit(
        [&](const auto& law) {
          // Whole lane blocks, the remainder one by one: the same bits either way
          // (core/lanes.hpp), so where a range starts does not matter.
          std::size_t p = begin;
          const bool stream = stream_force_rows();
          if (settings.simd_lanes) {
            // From a row that starts a lane block of the table's columns on: a block
            // loaded across two cache lines costs twice.
            for (; p < end && p % kLanes != 0; ++p) pair_contact(law, p, pairs, particles, dt, sums);
            for (; p + kLanes <= end; p += kLanes) {
              if (sum && p + kPrefetchRows + kLanes <= end)
                prefetch_block(pairs, particles, targets, p + kPrefetchRows);
              pair_contacts_lanes(law, p, pairs, particles, dt, stream, sums);
            }
          }
          for (; p < end; ++p) pair_contact(law, p, pairs, particles, dt, sums);
          if (stream) stream_fence();
        },
        pair_laws_[0]);
    return;
  }
  for (std::size_t p = begin; p < end; ++p) {
    const AnyContactLaw& any = pair_law(particles.material[pairs.first[p]], particles.material[pairs.second[p]]);
    std::visit([&](const auto& law) { pair_contact(law, p, pairs, particles, dt, sums); }, any);
  }
}

std::size_t World::compute_wall_forces(std::size_t begin, std::size_t end) {
  const double dt = dt_;
  WallContactTable& t = wall_contacts;
  std::size_t overflow = kNoOverflow;
  for (std::size_t c = begin; c < end; ++c) {
    const std::uint32_t s = t.sphere[c];
    const Wall& wall = walls[t.wall[c]];
    const AnyContactLaw& any = wall_law(particles.material[s], t.wall[c]);
    const std::size_t slot0 = t.slot_start[c];
    const Vec3 centre = particles.position[s];
    const double r = particles.radius[s];
    if (const auto* plane = std::get_if<PlaneShape>(&wall.shape)) {
      const Vec3 point = plane->point + wall.translation;
      const double height = dot(centre - point, plane->normal);
      bool touching = height < r;
      if (touching && plane->bounded) {
        const Vec3 in_plane = centre - point;
        touching = std::abs(dot(in_plane, plane->axis_u)) <= plane->half_u &&
                   std::abs(dot(in_plane, plane->axis_v)) <= plane->half_v;
      }
      if (!touching) {
        if (t.feature[slot0] != kNoFeature) clear_slot(t, slot0);
        continue;
      }
      if (t.feature[slot0] == kNoFeature) t.history[slot0] = ContactHistory{};
      t.feature[slot0] = 0;
      std::visit([&](const auto& law) { wall_contact(law, slot0, t, particles, s, wall, -plane->normal, height, dt); },
                 any);
      continue;
    }
    const auto& mesh = std::get<MeshShape>(wall.shape).mesh;
    MeshContactPoint found[kMeshSlots];
    const Vec3 local = centre - wall.translation;
    const int count = find_mesh_contacts(mesh, t.triangles.data() + t.triangle_start[c],
                                         t.triangle_start[c + 1] - t.triangle_start[c], local, r, found, kMeshSlots);
    if (count > kMeshSlots) {
      overflow = std::min(overflow, c);
      continue;
    }
    // Match the contacts found now with the slots of the last step.
    std::uint32_t old_feature[kMeshSlots];
    ContactHistory old_history[kMeshSlots];
    bool used[kMeshSlots] = {false, false, false, false};
    for (int k = 0; k < kMeshSlots; ++k) {
      old_feature[k] = t.feature[slot0 + k];
      old_history[k] = t.history[slot0 + k];
    }
    Vec3 normals[kMeshSlots];
    int source[kMeshSlots];
    for (int i = 0; i < count; ++i) {
      normals[i] = (1.0 / found[i].distance) * (found[i].point - local);
      source[i] = -1;
      for (int k = 0; k < kMeshSlots; ++k)
        if (!used[k] && old_feature[k] == found[i].feature) {
          source[i] = k;
          used[k] = true;
        }
    }
    for (int i = 0; i < count; ++i) {
      if (source[i] >= 0) continue;
      double best = kHistoryTransferCosine;
      for (int k = 0; k < kMeshSlots; ++k) {
        if (used[k] || old_feature[k] == kNoFeature) continue;
        const double c_ = dot(old_history[k].previous_normal, normals[i]);
        if (c_ > best) {
          best = c_;
          source[i] = k;
        }
      }
      if (source[i] >= 0) used[source[i]] = true;
    }
    for (int i = 0; i < kMeshSlots; ++i) {
      const std::size_t slot = slot0 + i;
      if (i >= count) {
        clear_slot(t, slot);
        continue;
      }
      t.feature[slot] = found[i].feature;
      t.history[slot] = source[i] >= 0 ? old_history[source[i]] : ContactHistory{};
      std::visit(
          [&](const auto& law) { wall_contact(law, slot, t, particles, s, wall, normals[i], found[i].distance, dt); },
          any);
    }
  }
  return overflow;
}

void World::throw_wall_overflow(std::size_t candidate) const {
  // Finds the contacts again without the slot limit, so the message can say where they are.
  const WallContactTable& t = wall_contacts;
  const std::uint32_t s = t.sphere[candidate];
  const Wall& wall = walls[t.wall[candidate]];
  const TriMesh& mesh = std::get<MeshShape>(wall.shape).mesh;
  constexpr int kListed = 16;
  MeshContactPoint found[kListed];
  const Vec3 local = particles.position[s] - wall.translation;
  const int count = find_mesh_contacts(mesh, t.triangles.data() + t.triangle_start[candidate],
                                       t.triangle_start[candidate + 1] - t.triangle_start[candidate], local,
                                       particles.radius[s], found, kListed);
  std::string where;
  for (int i = 0; i < std::min(count, kListed); ++i) {
    const std::uint32_t f = found[i].feature;
    const char* kind = f < mesh.face_feature(static_cast<std::uint32_t>(mesh.face_count()))
                           ? "face"
                           : (f < mesh.vertex_feature(0) ? "edge" : "vertex");
    const Vec3 p = found[i].point + wall.translation;
    where += fmt::format("{}{} at ({:.6g}, {:.6g}, {:.6g}) m", i > 0 ? "; " : "", kind, p.x, p.y, p.z);
  }
  throw NumericalError(fmt::format(
      "step {}: sphere {} (radius {:.4g} m at ({:.6g}, {:.6g}, {:.6g}) m) touches {} features of mesh wall '{}' at "
      "once, more than its {} contact slots: {}; the mesh has features much smaller than the spheres",
      steps_, s, particles.radius[s], particles.position[s].x, particles.position[s].y, particles.position[s].z, count,
      wall.name, kMeshSlots, where));
}

// g + 0: a −0 component (a user's "-0.0") taken as +0, so that no sum starts at −0
// and a zero row changes no sum (add_pair).
Vec3 World::summing_gravity() const { return settings.gravity + Vec3{}; }

void World::start_force_sums(std::size_t begin, std::size_t end) {
  ParticleStore& s = particles;
  const Vec3 g = summing_gravity();
  for (std::size_t i = begin; i < end; ++i) {
    s.force[i] = s.mass[i] * g;
    s.torque[i] = Vec3{};
  }
}

void World::add_wall_forces(std::size_t begin, std::size_t end) {
  ParticleStore& s = particles;
  const WallContactTable& w = wall_contacts;
  for (std::size_t i = begin; i < end; ++i)
    for (std::uint32_t c = w.sphere_start[i]; c < w.sphere_start[i + 1]; ++c)
      for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot) {
        s.force[i] -= w.force_on_wall[slot];
        s.torque[i] += w.torque_on_sphere[slot];
      }
}

void World::gather_sphere_forces(std::size_t begin, std::size_t end) {
  ParticleStore& s = particles;
  const PairTable& t = pairs;
  const WallContactTable& w = wall_contacts;
  const Vec3 g = summing_gravity();
  for (std::size_t i = begin; i < end; ++i) {
    Vec3 f = s.mass[i] * g;
    Vec3 m{};
    for (std::uint32_t k = t.second_start[i]; k < t.second_start[i + 1]; ++k) {
      const std::uint32_t p = t.second_pairs[k];
      f += t.force_on_second[p];
      m += t.torque_on_second[p];
    }
    for (std::uint32_t p = t.first_start[i]; p < t.first_start[i + 1]; ++p) {
      f -= t.force_on_second[p];
      m += t.torque_on_first[p];
    }
    for (std::uint32_t c = w.sphere_start[i]; c < w.sphere_start[i + 1]; ++c)
      for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot) {
        f -= w.force_on_wall[slot];
        m += w.torque_on_sphere[slot];
      }
    s.force[i] = f;
    s.torque[i] = m;
  }
}

void World::gather_wall_forces() {
  const WallContactTable& w = wall_contacts;
  for (Wall& wall : walls) {
    wall.force = Vec3{};
    wall.moment = Vec3{};
    wall.stiffness = 0.0;
    wall.contact_count = 0;
  }
  for (std::size_t c = 0; c < w.candidate_count(); ++c) {
    Wall& wall = walls[w.wall[c]];
    for (std::uint32_t slot = w.slot_start[c]; slot < w.slot_start[c + 1]; ++slot) {
      if (w.feature[slot] == kNoFeature) continue;
      wall.force += w.force_on_wall[slot];
      wall.moment += w.moment_on_wall[slot];
      wall.stiffness += w.normal_stiffness[slot];
      ++wall.contact_count;
    }
  }
}

}  // namespace sandwall
