// World::save_state / load_state: a versioned little-endian binary image of the
// dynamic state (see world.hpp). Geometry (wall shapes) is not stored: the loading
// World is built from the same configuration and must have the same walls.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <type_traits>

#include "sandwall/core/error.hpp"
#include "sandwall/world/world.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sandwall {
namespace {

constexpr char kMagic[16] = "SANDWALL-STATE";
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.write(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    value<std::uint64_t>(v.size());
    if (!v.empty())
      out_.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
  }
  // Columns are written as rows: the file layout does not depend on the memory one.
  void array(const HistoryColumns& c) { array(c.rows()); }
  // Pair images as the shift vectors (the file's layout since version 1).
  void images(const PairTable& t) {
    std::vector<Vec3> shifts(t.size());
    for (std::size_t p = 0; p < shifts.size(); ++p) shifts[p] = t.shift(p);
    array(shifts);
  }
  void text(const std::string& s) {
    value<std::uint64_t>(s.size());
    out_.write(s.data(), static_cast<std::streamsize>(s.size()));
  }

 private:
  std::ofstream& out_;
};

class Reader {
 public:
  Reader(std::ifstream& in, const std::string& path) : in_(in), path_(path) {}
  template <class T>
  void value(T& v) {
    in_.read(reinterpret_cast<char*>(&v), sizeof(T));
    check();
  }
  template <class T>
  void array(std::vector<T>& v) {
    std::uint64_t n = 0;
    value(n);
    if (n > (1ull << 40) / sizeof(T)) throw InputError(path_ + ": corrupt state file (absurd array size)");
    v.resize(n);
    if (n) in_.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    check();
  }
  void array(HistoryColumns& c) { columns<ContactHistory>(c); }
  // The image shifts are set from the domain after loading (PairTable::set_domain).
  void images(PairTable& t) {
    std::vector<Vec3> shifts;
    array(shifts);
    t.image.resize(shifts.size());
    for (std::size_t p = 0; p < shifts.size(); ++p) t.image[p] = image_of_shift(shifts[p]);
  }
  void text(std::string& s) {
    std::uint64_t n = 0;
    value(n);
    if (n > 4096) throw InputError(path_ + ": corrupt state file (absurd name length)");
    s.resize(n);
    in_.read(s.data(), static_cast<std::streamsize>(n));
    check();
  }

 private:
  template <class Row, class Columns>
  void columns(Columns& c) {
    std::vector<Row> rows;
    array(rows);
    c.set_rows(rows);
  }
  void check() {
    if (!in_) throw InputError(path_ + ": state file is truncated or unreadable");
  }
  std::ifstream& in_;
  const std::string& path_;
};

template <class IO, class P>
void particle_arrays(IO& io, P& p) {
  io.array(p.position);
  io.array(p.velocity);
  io.array(p.angular_velocity);
  io.array(p.force);
  io.array(p.torque);
  io.array(p.radius);
  io.array(p.mass);
  io.array(p.inverse_mass);
  io.array(p.inverse_inertia);
  io.array(p.material);
  io.array(p.id);
  io.array(p.rotation);
  io.array(p.displacement);
  io.array(p.orientation);
}

template <class IO, class T>
void pair_arrays(IO& io, T& t) {
  io.array(t.first);
  io.array(t.second);
  io.images(t);
  io.array(t.history);
  io.array(t.touching);
  io.array(t.force_on_second);
  io.array(t.torque_on_first);
  io.array(t.torque_on_second);
  io.array(t.first_start);
  io.array(t.second_start);
  io.array(t.second_pairs);
}

template <class IO, class T>
void wall_contact_arrays(IO& io, T& t) {
  io.array(t.sphere);
  io.array(t.wall);
  io.array(t.slot_start);
  io.array(t.triangle_start);
  io.array(t.triangles);
  io.array(t.sphere_start);
  io.array(t.feature);
  io.array(t.history);
  io.array(t.force_on_wall);
  io.array(t.torque_on_sphere);
  io.array(t.moment_on_wall);
  io.array(t.contact_point);
  io.array(t.normal_stiffness);
}

// A wall's motion and resultants (its shape comes from the configuration).
template <class IO, class W>
void wall_fields(IO& io, W& wall) {
  io.value(wall.surface);
  io.value(wall.translation);
  io.value(wall.velocity);
  io.value(wall.force);
  io.value(wall.moment);
  io.value(wall.stiffness);
  io.value(wall.contact_count);
}

// Materials hold a name; everything else is plain data written field by field.
template <class IO, class M>
void material_fields(IO& io, M& m) {
  io.text(m.name);
  io.value(m.density);
  io.value(m.contact_modulus);
  io.value(m.stiffness_ratio);
  io.value(m.friction_angle);
  io.value(m.rolling);
  io.value(m.rolling_stiffness);
  io.value(m.rolling_limit);
  io.value(m.twisting);
  io.value(m.twisting_stiffness);
  io.value(m.twisting_limit);
  io.value(m.normal_model);
}

}  // namespace

template <class IO>
void World::state_fields(IO& io) {
  particle_arrays(io, particles);
  pair_arrays(io, pairs);
  wall_contact_arrays(io, wall_contacts);
  io.value(domain);
  io.value(time_);
  io.value(steps_);
  io.value(dt_);
  io.value(critical_dt_);
  io.value(skin_);
  io.value(rebuilds_);
  io.value(rebuild_needed_);
  io.value(max_sphere_drift2_);
  io.array(position_at_rebuild_);
  io.array(wall_translation_at_rebuild_);
}

void World::save_state(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot open the state file for writing");
    Writer w(out);
    out.write(kMagic, sizeof kMagic);
    w.value(kVersion);
    w.value<std::uint64_t>(materials.size());
    for (Material m : materials) material_fields(w, m);
    w.value<std::uint64_t>(walls.size());
    for (const Wall& wall : walls) wall_fields(w, const_cast<Wall&>(wall));  // the writer only reads
    const_cast<World*>(this)->state_fields(w);                               // the writer only reads
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path + ": writing the state file failed (disk full or not writable?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw InputError(path + ": cannot rename the written state file into place");
}

void World::load_state(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the state file for reading");
  Reader r(in, path);
  char magic[16] = {};
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw InputError(path + ": not a sandwall state file");
  std::uint32_t version = 0;
  r.value(version);
  if (version != kVersion)
    throw InputError(path + ": state file version " + std::to_string(version) + ", this build reads " +
                     std::to_string(kVersion));
  std::uint64_t count = 0;
  r.value(count);
  materials.assign(count, Material{});
  for (Material& m : materials) material_fields(r, m);
  r.value(count);
  if (count != walls.size())
    throw InputError(path + ": the state holds " + std::to_string(count) + " walls, this setup has " +
                     std::to_string(walls.size()) + "; load it into the configuration that wrote it");
  for (Wall& wall : walls) wall_fields(r, wall);
  state_fields(r);
  pairs.set_domain(domain);
  validate();
  build_laws();
  build_wall_grids();
#ifdef _OPENMP
  if (settings.threads > 0) omp_set_num_threads(settings.threads);
#endif
  prepared_ = true;
}

}  // namespace sandwall
