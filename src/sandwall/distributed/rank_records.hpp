// What travels between the ranks of a decomposed specimen (docs/engine.md "Domain
// decomposition"): bytes written and read in order, and the record of a sphere with
// everything it carries. Shared by the step's exchange (slab_exchange.cpp) and the
// whole put together from its parts (world_part.cpp). Built only with MPI
// (SANDWALL_HAVE_MPI); for this directory's sources only.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "sandwall/core/quaternion.hpp"
#include "sandwall/core/vec3.hpp"
#include "sandwall/particles/particle_store.hpp"
#include "sandwall/world/clumps.hpp"

namespace sandwall::rank_records {

// Records travel as raw bytes between ranks of one build on one kind of machine.
class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  std::vector<char> bytes;
};

class ByteReader {
 public:
  explicit ByteReader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  bool done() const { return at_ >= bytes_.size(); }

 private:
  const std::vector<char>& bytes_;
  std::size_t at_ = 0;
};

// Everything a sphere carries (ParticleStore's arrays), and where it belongs.
struct SphereRecord {
  std::uint32_t global_index, id;
  std::uint16_t material;
  Vec3 position, velocity, angular_velocity, force, torque, rotation, displacement;
  Quaternion orientation;
  double radius, mass, inverse_mass, inverse_inertia;
};

inline SphereRecord sphere_record(const ParticleStore& p, std::size_t i, std::uint32_t global_index) {
  return {global_index,          p.id[i],     p.material[i], p.position[i],     p.velocity[i],
          p.angular_velocity[i], p.force[i],  p.torque[i],   p.rotation[i],     p.displacement[i],
          p.orientation[i],      p.radius[i], p.mass[i],     p.inverse_mass[i], p.inverse_inertia[i]};
}

// The spheres of `records`, in their order.
inline ParticleStore sphere_rows(const std::vector<SphereRecord>& records) {
  const std::size_t m = records.size();
  ParticleStore next;
  next.position.resize(m);
  next.velocity.resize(m);
  next.angular_velocity.resize(m);
  next.force.resize(m);
  next.torque.resize(m);
  next.radius.resize(m);
  next.mass.resize(m);
  next.inverse_mass.resize(m);
  next.inverse_inertia.resize(m);
  next.material.resize(m);
  next.id.resize(m);
  next.rotation.resize(m);
  next.displacement.resize(m);
  next.orientation.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const SphereRecord& r = records[k];
    next.position[k] = r.position;
    next.velocity[k] = r.velocity;
    next.angular_velocity[k] = r.angular_velocity;
    next.force[k] = r.force;
    next.torque[k] = r.torque;
    next.radius[k] = r.radius;
    next.mass[k] = r.mass;
    next.inverse_mass[k] = r.inverse_mass;
    next.inverse_inertia[k] = r.inverse_inertia;
    next.material[k] = r.material;
    next.id[k] = r.id;
    next.rotation[k] = r.rotation;
    next.displacement[k] = r.displacement;
    next.orientation[k] = r.orientation;
  }
  return next;
}

// A clump's body (world/clumps.hpp) with its members: a body is owned whole by one
// rank, with all its members, and travels with them.
struct BodyRecord {
  std::uint32_t global_body, shape, members;
  Vec3 position, velocity, angular_momentum;
  Quaternion orientation;
  double scale, mass;
  std::array<double, 3> inertia;
};
struct MemberRecord {
  std::uint32_t sphere;  // global index
  Vec3 shift;
};
struct TravellingBody {
  BodyRecord head;
  std::vector<MemberRecord> members;
};

// Body b of `c` as it travels, its members named by `global_index` of their spheres
// (by the spheres' own indices where there is none: `c` is the whole specimen's).
inline TravellingBody travelling_body(const Clumps& c, std::size_t b, std::uint32_t global_body,
                                      const std::vector<std::uint32_t>* global_index = nullptr) {
  const std::uint32_t first = c.member_start[b], end = c.member_start[b + 1];
  TravellingBody body{{global_body, c.shape[b], end - first, c.position[b], c.velocity[b], c.angular_momentum[b],
                       c.orientation[b], c.scale[b], c.mass[b], c.inertia[b]},
                      {}};
  for (std::uint32_t k = first; k < end; ++k)
    body.members.push_back({global_index ? (*global_index)[c.member[k]] : c.member[k], c.member_shift[k]});
  return body;
}

inline void put_body(ByteWriter& out, const TravellingBody& body) {
  out.put(body.head);
  for (const MemberRecord& m : body.members) out.put(m);
}

inline TravellingBody get_body(ByteReader& in) {
  TravellingBody body{in.get<BodyRecord>(), {}};
  for (std::uint32_t k = 0; k < body.head.members; ++k) body.members.push_back(in.get<MemberRecord>());
  return body;
}

// `bodies`, in their order, as the bodies of `c` (its templates kept) in a World of
// `n` spheres where the sphere of global index g is local(g); every member must be
// there.
template <class Local>
void fill_bodies(Clumps& c, const std::vector<TravellingBody>& bodies, std::size_t n, Local local) {
  const std::size_t nb = bodies.size();
  c.shape.resize(nb);
  c.position.resize(nb);
  c.velocity.resize(nb);
  c.angular_momentum.resize(nb);
  c.orientation.resize(nb);
  c.scale.resize(nb);
  c.mass.resize(nb);
  c.inertia.resize(nb);
  c.member_start.assign(1, 0);
  c.member.clear();
  c.member_shift.clear();
  c.body_of.assign(n, Clumps::kNoBody);
  for (std::size_t b = 0; b < nb; ++b) {
    const BodyRecord& r = bodies[b].head;
    c.shape[b] = r.shape;
    c.position[b] = r.position;
    c.velocity[b] = r.velocity;
    c.angular_momentum[b] = r.angular_momentum;
    c.orientation[b] = r.orientation;
    c.scale[b] = r.scale;
    c.mass[b] = r.mass;
    c.inertia[b] = r.inertia;
    for (const MemberRecord& m : bodies[b].members) {
      const std::uint32_t i = local(m.sphere);
      if (i >= n)
        throw std::logic_error("a member of clump " + std::to_string(r.global_body) + " is not with its body");
      c.member.push_back(i);
      c.member_shift.push_back(m.shift);
      c.body_of[i] = static_cast<std::uint32_t>(b);
    }
    c.member_start.push_back(static_cast<std::uint32_t>(c.member.size()));
  }
}

// The places that decide which rank owns each sphere, from the spheres' `place`: a
// free sphere's own; a member's that of its body's first member, so that a body is
// owned whole, by one rank, wherever its members lie. Members of bodies `c` does not
// hold keep their own places.
inline std::vector<Vec3> owner_places(const Clumps& c, const std::vector<Vec3>& place) {
  std::vector<Vec3> out = place;
  for (std::size_t b = 0; b < c.size(); ++b)
    for (std::uint32_t k = c.member_start[b] + 1; k < c.member_start[b + 1]; ++k)
      out[c.member[k]] = place[c.member[c.member_start[b]]];
  return out;
}

// m, the farthest along x a member of `c`'s bodies lies from its body's first member.
inline double member_reach(const Clumps& c, const std::vector<Vec3>& place) {
  double reach = 0.0;
  for (std::size_t b = 0; b < c.size(); ++b) {
    const double x = place[c.member[c.member_start[b]]].x;
    for (std::uint32_t k = c.member_start[b] + 1; k < c.member_start[b + 1]; ++k)
      reach = std::max(reach, std::abs(place[c.member[k]].x - x));
  }
  return reach;
}

inline std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

}  // namespace sandwall::rank_records
