// What travels between the ranks of a decomposed specimen (docs/engine.md "Domain
// decomposition"): bytes written and read in order, and the record of a sphere with
// everything it carries. Shared by the step's exchange (slab_exchange.cpp) and the
// whole put together from its parts (world_part.cpp). Built only with MPI
// (SANDWALL_HAVE_MPI); for this directory's sources only.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "sandwall/core/quaternion.hpp"
#include "sandwall/core/vec3.hpp"
#include "sandwall/particles/particle_store.hpp"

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

inline std::uint64_t key(std::uint32_t a, std::uint32_t b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

}  // namespace sandwall::rank_records
