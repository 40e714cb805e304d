// World::save_state / load_state: a versioned little-endian binary image of the
// dynamic state (see world.hpp). Geometry (wall shapes) is not stored: the loading
// World is built from the same configuration and must have the same walls.
//
// Version 2 adds, after the version, a text note (the scenario's record of the setup
// that wrote the state, docs/configuration.md "Loading a saved state"), and at the
// end a 64-bit FNV-1a checksum of every byte after the magic: a damaged file is
// refused instead of resumed. Only padding-free types are written as raw bytes, so
// identical states give identical files. Version 3 adds each material's rolling lever
// (Material::rolling_limit_radius), which was a World setting before. Version 4 adds
// the growth bookkeeping: the largest growth of a radius since the last rebuild and
// the R_max the mesh grids were built for — without them a state saved while grains
// grow resumed with another neighbour-rebuild schedule. Version 1–3 files (no note
// and no checksum; no lever; no growth bookkeeping: zero growth, grids for the
// loaded radii, exact for a state saved after the growth) are still read. Version 5
// adds the clumps (clumps.hpp): their templates and bodies. It is written only by a
// World that has bodies; a World of spheres writes version 4, the bytes it wrote before.
// Version 6 adds the cells of the spheres' Morton order (WorldSettings::morton_cells),
// after the clumps: a World sorting in the near-cube cells writes it, one that sorts in
// the cells of the box's proportions writes version 4 or 5 as before, and a file
// before version 6 loads with those — a run stopped by a version before the near-cube
// cells sorts again as it would have.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <type_traits>
#include <variant>

#include "sandwall/core/error.hpp"
#include "sandwall/world/world.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sandwall {
namespace {

constexpr char kMagic[16] = "SANDWALL-STATE";
constexpr std::uint32_t kVersion = 6;
constexpr std::uint32_t kClumpsVersion = 5;       // what a World with clumps wrote before version 6
constexpr std::uint32_t kSpheresOnlyVersion = 4;  // what a World without clumps wrote before version 6
constexpr std::uint32_t kOldestVersion = 1;
constexpr std::uint64_t kNoteLimit = 1u << 20;  // bytes of the setup note

// Types written as their bytes: numbers and enums, and the structs of doubles only
// (no padding, whose bytes would be whatever memory held).
template <class T>
constexpr bool kPlainBytes = std::is_arithmetic_v<T> || std::is_enum_v<T> || std::is_same_v<T, Vec3> ||
                             std::is_same_v<T, Quaternion> || std::is_same_v<T, ContactHistory>;
static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(Quaternion) == 4 * sizeof(double));
static_assert(sizeof(ContactHistory) == 10 * sizeof(double));

// FNV-1a over a byte stream (the state file's checksum).
class Checksum {
 public:
  void add(const char* bytes, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      hash_ ^= static_cast<unsigned char>(bytes[i]);
      hash_ *= 1099511628211ull;
    }
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

class Writer {
 public:
  explicit Writer(std::ofstream& out) : out_(out) {}
  template <class T>
  void value(const T& v) {
    static_assert(kPlainBytes<T>, "write the fields of a struct one by one (padding)");
    bytes(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T, class A>
  void array(const std::vector<T, A>& v) {
    static_assert(kPlainBytes<T>, "write the fields of a struct one by one (padding)");
    value<std::uint64_t>(v.size());
    if (!v.empty()) bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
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
    bytes(s.data(), s.size());
  }
  void padding(std::size_t n) {
    static constexpr char kZeros[8] = {};
    bytes(kZeros, n);
  }
  void checksum() {
    const std::uint64_t sum = checksum_.value();
    out_.write(reinterpret_cast<const char*>(&sum), sizeof sum);
  }

 private:
  void bytes(const char* data, std::size_t n) {
    out_.write(data, static_cast<std::streamsize>(n));
    checksum_.add(data, n);
  }
  std::ofstream& out_;
  Checksum checksum_;
};

class Reader {
 public:
  Reader(std::ifstream& in, const std::string& path, std::uint64_t file_size)
      : in_(in), path_(path), file_size_(file_size) {}
  template <class T>
  void value(T& v) {
    static_assert(kPlainBytes<T>);
    if constexpr (std::is_same_v<T, bool>) {
      // A byte, and only 0 or 1 is a bool.
      std::uint8_t b = 0;
      bytes(reinterpret_cast<char*>(&b), 1);
      if (b > 1) throw InputError(path_ + ": corrupt state file (a flag of value " + std::to_string(b) + ")");
      v = b != 0;
    } else {
      bytes(reinterpret_cast<char*>(&v), sizeof(T));
    }
  }
  template <class T, class A>
  void array(std::vector<T, A>& v) {
    static_assert(kPlainBytes<T>);
    std::uint64_t n = 0;
    value(n);
    // Bounded by what the file still holds before anything is allocated.
    if (n > remaining() / sizeof(T))
      throw InputError(path_ + ": corrupt state file (an array of " + std::to_string(n) + " entries in a file of " +
                       std::to_string(file_size_) + " bytes)");
    v.resize(n);
    if (n) bytes(reinterpret_cast<char*>(v.data()), n * sizeof(T));
  }
  void array(HistoryColumns& c) { columns<ContactHistory>(c); }
  // The image shifts are set from the domain after loading (PairTable::set_domain).
  void images(PairTable& t) {
    std::vector<Vec3> shifts;
    array(shifts);
    t.image.resize(shifts.size());
    for (std::size_t p = 0; p < shifts.size(); ++p) t.image[p] = image_of_shift(shifts[p]);
  }
  void text(std::string& s, std::uint64_t limit = 4096) {
    std::uint64_t n = 0;
    value(n);
    if (n > limit || n > remaining()) throw InputError(path_ + ": corrupt state file (absurd text length)");
    s.resize(n);
    bytes(s.data(), n);
  }
  void padding(std::size_t n) {
    char skipped[8];
    bytes(skipped, n);
  }
  // The stored checksum against that of everything read, and nothing after it.
  void verify_checksum() {
    std::uint64_t stored = 0;
    in_.read(reinterpret_cast<char*>(&stored), sizeof stored);
    if (!in_) throw InputError(path_ + ": state file is truncated (no checksum)");
    if (stored != checksum_.value())
      throw InputError(path_ + ": state file is damaged (checksum mismatch); use an earlier copy or prepare again");
    if (in_.peek() != std::char_traits<char>::eof())
      throw InputError(path_ + ": state file has bytes after its checksum");
  }

 private:
  template <class Row, class Columns>
  void columns(Columns& c) {
    std::vector<Row> rows;
    array(rows);
    c.set_rows(rows);
  }

 public:
  // Bytes of the file after the read position; reading through checksums them.
  std::uint64_t remaining() {
    const auto at = in_.tellg();
    return at < 0 ? 0 : file_size_ - static_cast<std::uint64_t>(at);
  }
  void bytes(char* data, std::size_t n) {
    in_.read(data, static_cast<std::streamsize>(n));
    if (!in_) throw InputError(path_ + ": state file is truncated or unreadable");
    checksum_.add(data, n);
  }

 private:
  std::ifstream& in_;
  const std::string& path_;
  std::uint64_t file_size_;
  Checksum checksum_;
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
  // The surface in the layout of version 1 (which wrote the struct's bytes), its
  // padding now zeros: friction f64, rolling u8, 7 zero bytes, k f64, infinite u8,
  // 7 zero bytes.
  io.value(wall.surface.friction_angle);
  io.value(wall.surface.rolling);
  io.padding(7);
  io.value(wall.surface.radius_ratio);
  io.value(wall.surface.infinite_radius);
  io.padding(7);
  io.value(wall.translation);
  io.value(wall.velocity);
  io.value(wall.force);
  io.value(wall.moment);
  io.value(wall.stiffness);
  io.value(wall.contact_count);
}

// Materials hold a name; everything else is plain data written field by field.
template <class IO, class M>
void material_fields(IO& io, M& m, std::uint32_t version) {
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
  if (version >= 3) io.value(m.rolling_limit_radius);
}

// The clumps, version 5: the templates flattened (per template its members' offsets
// and radii, then its volume, principal moments, equivalent diameter, centroid and
// rotation), then every array of the bodies and members.
template <class IO>
void clump_fields(IO& io, Clumps& c) {
  constexpr bool writing = std::is_same_v<IO, Writer>;
  std::vector<std::uint32_t> start{0};
  std::vector<double> numbers, inertia;
  std::vector<Vec3> vectors;
  if constexpr (writing) {
    for (const ClumpTemplate& t : c.templates) {
      start.push_back(start.back() + static_cast<std::uint32_t>(t.members.size()));
      for (const ClumpMember& m : t.members) {
        vectors.push_back(m.offset);
        numbers.push_back(m.radius);
      }
      vectors.push_back(t.centroid);
      numbers.insert(numbers.end(), {t.volume, t.principal_inertia[0], t.principal_inertia[1], t.principal_inertia[2],
                                     t.equivalent_diameter});
      for (const auto& row : t.rotation) numbers.insert(numbers.end(), row.begin(), row.end());
    }
    for (const auto& i : c.inertia) inertia.insert(inertia.end(), i.begin(), i.end());
  }
  io.array(start);
  io.array(numbers);
  io.array(vectors);
  io.array(c.shape);
  io.array(c.member_start);
  io.array(c.position);
  io.array(c.velocity);
  io.array(c.angular_momentum);
  io.array(c.orientation);
  io.array(c.scale);
  io.array(c.mass);
  io.array(inertia);
  io.array(c.member);
  io.array(c.member_shift);
  io.array(c.body_of);
  if constexpr (!writing) {
    const std::size_t templates = start.empty() ? 0 : start.size() - 1;
    bool rising = !start.empty() && start.front() == 0;
    for (std::size_t k = 0; rising && k < templates; ++k) rising = start[k] < start[k + 1];  // a member at least
    if (!rising || vectors.size() != start.back() + templates || numbers.size() != start.back() + 14 * templates ||
        inertia.size() != 3 * c.shape.size())
      throw InputError("corrupt state file (clump templates of inconsistent lengths)");
    c.templates.assign(templates, {});
    std::size_t v = 0, n = 0;
    for (std::size_t k = 0; k < templates; ++k) {
      ClumpTemplate& t = c.templates[k];
      for (std::uint32_t m = start[k]; m < start[k + 1]; ++m) t.members.push_back({vectors[v++], numbers[n++]});
      t.centroid = vectors[v++];
      t.volume = numbers[n++];
      for (double& i : t.principal_inertia) i = numbers[n++];
      t.equivalent_diameter = numbers[n++];
      for (auto& row : t.rotation)
        for (double& x : row) x = numbers[n++];
    }
    c.inertia.resize(c.shape.size());
    for (std::size_t b = 0; b < c.shape.size(); ++b)
      c.inertia[b] = {inertia[3 * b], inertia[3 * b + 1], inertia[3 * b + 2]};
  }
}

// A state file open for reading, after its magic and format version (both checked).
struct StateFile {
  explicit StateFile(const std::string& path)
      : in(path, std::ios::binary), reader(in, path, size_of(path)), version(read_version(path)) {}
  std::ifstream in;
  Reader reader;
  std::uint32_t version;

 private:
  static std::uint64_t size_of(const std::string& path) {
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) throw InputError(path + ": cannot open the state file for reading");
    return size;
  }
  std::uint32_t read_version(const std::string& path) {
    if (!in) throw InputError(path + ": cannot open the state file for reading");
    char magic[16] = {};
    in.read(magic, sizeof magic);
    if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0) throw InputError(path + ": not a sandwall state file");
    std::uint32_t v = 0;
    reader.value(v);
    if (v < kOldestVersion || v > kVersion)
      throw InputError(path + ": state file version " + std::to_string(v) + ", this build reads " +
                       std::to_string(kOldestVersion) + " to " + std::to_string(kVersion));
    return v;
  }
};

}  // namespace

template <class IO>
void World::state_fields(IO& io, std::uint32_t version) {
  particle_arrays(io, particles);
  pair_arrays(io, pairs);
  wall_contact_arrays(io, wall_contacts);
  // The domain in the layout of version 1: lower, upper, three periodic flags (u8),
  // 5 zero bytes.
  io.value(domain.lower);
  io.value(domain.upper);
  for (bool& periodic : domain.periodic) io.value(periodic);
  io.padding(5);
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
  if (version >= 4) {
    io.value(radius_growth_);
    io.value(wall_grid_radius_);
  }
  if (version >= 5) clump_fields(io, clumps);
  if (version >= 6) io.value(settings.morton_cells);
}

void World::save_state(const std::string& path, const std::string& note) const {
  if (exchange_) throw InputError(path + ": one part of a decomposed specimen cannot yet be saved as a state file");
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path + ": cannot open the state file for writing");
    Writer w(out);
    out.write(kMagic, sizeof kMagic);
    const std::uint32_t version = settings.morton_cells != MortonCells::box_proportions ? kVersion
                                  : clumps.empty()                                      ? kSpheresOnlyVersion
                                                                                        : kClumpsVersion;
    w.value(version);
    w.text(note);
    w.value<std::uint64_t>(materials.size());
    for (Material m : materials) material_fields(w, m, version);
    w.value<std::uint64_t>(walls.size());
    for (const Wall& wall : walls) wall_fields(w, const_cast<Wall&>(wall));  // the writer only reads
    const_cast<World*>(this)->state_fields(w, version);                      // the writer only reads
    w.checksum();
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw IoError(path + ": writing the state file failed (disk full or not writable?)");
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw IoError(path + ": cannot rename the written state file into place");
}

namespace {

// A compressed-row index: `start` has rows + 1 entries, rises from 0 to `total`.
bool is_row_index(const std::vector<std::uint32_t>& start, std::size_t rows, std::size_t total) {
  if (start.size() != rows + 1 || start.front() != 0 || start.back() != total) return false;
  for (std::size_t k = 0; k < rows; ++k)
    if (start[k] > start[k + 1]) return false;
  return true;
}

}  // namespace

// Every array of a table as long as the table, every index in range and every
// derived index the one its rows imply: a file that passed its checksum but was
// written wrong (or made up) must not be indexed out of bounds by the first step.
void World::check_loaded_state(const std::string& path) const {
  const auto fail = [&](const std::string& what) { throw InputError(path + ": corrupt state file (" + what + ")"); };
  for (const Material& m : materials)
    if (m.normal_model != NormalModel::linear && m.normal_model != NormalModel::hertz_mindlin)
      fail("a material of an unknown contact model");
  for (const Material& m : materials)
    if (m.rolling_limit_radius != RollingLimitRadius::mean && m.rolling_limit_radius != RollingLimitRadius::min)
      fail("a material of an unknown rolling lever");
  if (!is_finite(domain.lower) || !is_finite(domain.upper)) fail("a domain that is not finite");
  const ParticleStore& p = particles;
  const std::size_t n = p.size();
  for (std::size_t size :
       {p.velocity.size(), p.angular_velocity.size(), p.force.size(), p.torque.size(), p.radius.size(), p.mass.size(),
        p.inverse_mass.size(), p.inverse_inertia.size(), p.material.size(), p.id.size(), p.rotation.size(),
        p.displacement.size(), p.orientation.size()})
    if (size != n) fail("sphere arrays of different lengths");
  // The places at the last rebuild are read unless the next step rebuilds anyway.
  if (!rebuild_needed_ && (position_at_rebuild_.size() != n || wall_translation_at_rebuild_.size() != walls.size()))
    fail("neighbour bookkeeping of another length");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(p.radius[i] > 0.0 && std::isfinite(p.radius[i]) && p.mass[i] > 0.0 && std::isfinite(p.mass[i]) &&
          std::isfinite(p.inverse_mass[i]) && std::isfinite(p.inverse_inertia[i])))
      fail("sphere " + std::to_string(i) + " has no positive finite radius or mass");
    if (!is_finite(p.position[i]) || !is_finite(p.velocity[i]) || !is_finite(p.angular_velocity[i]))
      fail("sphere " + std::to_string(i) + " is not finite");
    if (p.material[i] >= materials.size()) fail("sphere " + std::to_string(i) + " has no material");
  }

  if (!clumps.empty() || !clumps.body_of.empty()) {
    const Clumps& c = clumps;
    const std::size_t nb = c.size(), nm = c.member.size();
    if (!is_row_index(c.member_start, nb, nm) || c.position.size() != nb || c.velocity.size() != nb ||
        c.angular_momentum.size() != nb || c.orientation.size() != nb || c.scale.size() != nb || c.mass.size() != nb ||
        c.inertia.size() != nb || c.member_shift.size() != nm || c.body_of.size() != n)
      fail("clump arrays of inconsistent lengths");
    for (std::size_t b = 0; b < nb; ++b) {
      if (c.shape[b] >= c.templates.size()) fail("a clump of a template that does not exist");
      if (c.member_start[b + 1] - c.member_start[b] != c.templates[c.shape[b]].members.size())
        fail("a clump with another number of members than its template");
      if (!(c.mass[b] > 0.0) || !(c.inertia[b][0] > 0.0 && c.inertia[b][1] > 0.0 && c.inertia[b][2] > 0.0) ||
          !(c.scale[b] > 0.0) || !std::isfinite(c.mass[b]) || !std::isfinite(c.scale[b]))
        fail("a clump without positive mass, moments and size");
      const ClumpTemplate& t = c.templates[c.shape[b]];
      for (const ClumpMember& m : t.members)
        if (!(m.radius > 0.0) || !std::isfinite(m.radius) || !is_finite(m.offset)) fail("a clump template's member");
      if (!(t.volume > 0.0) || !(t.principal_inertia[0] > 0.0) || !(t.principal_inertia[1] > 0.0) ||
          !(t.principal_inertia[2] > 0.0) || !std::isfinite(t.principal_inertia[2]))
        fail("a clump template without positive volume and moments");
      const Quaternion& q = c.orientation[b];
      if (!is_finite(c.position[b]) || !is_finite(c.velocity[b]) || !is_finite(c.angular_momentum[b]) ||
          !std::isfinite(q.w) || !is_finite(q.v) || !(std::abs(q.w * q.w + norm2(q.v) - 1.0) < 1e-6) ||
          !std::isfinite(c.inertia[b][0]) || !std::isfinite(c.inertia[b][1]) || !std::isfinite(c.inertia[b][2]))
        fail("clump " + std::to_string(b) + " is not finite or not a rotation");
      for (std::uint32_t k = c.member_start[b]; k < c.member_start[b + 1]; ++k)
        if (c.member[k] >= n || c.body_of[c.member[k]] != b || !is_finite(c.member_shift[k]))
          fail("a clump member that is not its sphere");
      // Each member where its body has it: a state the World wrote holds them there to
      // the bit (every step and rebuild puts them there).
      for (std::uint32_t k = c.member_start[b]; k < c.member_start[b + 1]; ++k) {
        const Vec3 there = c.member_position(b, k), here = p.position[c.member[k]];
        if (!is_finite(there) || !(norm(there - here) <= 1e-9 * p.radius[c.member[k]] + 1e-12 * norm(here)))
          fail("clump " + std::to_string(b) + " has a member away from where the body holds it");
      }
    }
  }

  const std::size_t np = pairs.size();
  if (pairs.second.size() != np || pairs.image.size() != np || pairs.history.size() != np ||
      pairs.touching.size() != np)
    fail("pair arrays of different lengths");
  for (std::size_t size : {pairs.force_on_second.size(), pairs.torque_on_first.size(), pairs.torque_on_second.size()})
    if (size != np && !(size == 0 && rebuild_needed_)) fail("pair force rows of another length");
  for (std::size_t q = 0; q < np; ++q)
    if (pairs.first[q] >= n || pairs.second[q] >= n || pairs.image[q] >= kImageCount)
      fail("pair " + std::to_string(q) + " names a sphere or image that does not exist");
  // The gather indices are read unless the next step rebuilds them.
  if (!rebuild_needed_ || !pairs.first_start.empty()) {
    if (!is_row_index(pairs.first_start, n, np) || !is_row_index(pairs.second_start, n, np) ||
        pairs.second_pairs.size() != np)
      fail("pair index of another size");
    for (std::size_t s = 0; s < n; ++s) {
      for (std::uint32_t q = pairs.first_start[s]; q < pairs.first_start[s + 1]; ++q)
        if (pairs.first[q] != s) fail("pair index out of order");
      for (std::uint32_t k = pairs.second_start[s]; k < pairs.second_start[s + 1]; ++k)
        if (pairs.second_pairs[k] >= np || pairs.second[pairs.second_pairs[k]] != s) fail("pair index out of order");
    }
  }

  const WallContactTable& t = wall_contacts;
  const std::size_t nc = t.candidate_count(), ns = t.slot_count();
  if (t.wall.size() != nc) fail("wall contact arrays of different lengths");
  for (std::size_t size : {t.history.size(), t.force_on_wall.size(), t.torque_on_sphere.size(), t.moment_on_wall.size(),
                           t.contact_point.size(), t.normal_stiffness.size()})
    if (size != ns) fail("wall contact slots of different lengths");
  if (!rebuild_needed_ || !t.sphere_start.empty()) {
    if (!is_row_index(t.slot_start, nc, ns) || !is_row_index(t.triangle_start, nc, t.triangles.size()) ||
        !is_row_index(t.sphere_start, n, nc))
      fail("wall contact index of another size");
    for (std::size_t c = 0; c < nc; ++c) {
      if (t.sphere[c] >= n || t.wall[c] >= walls.size())
        fail("a wall contact names a sphere or wall that does not exist");
      const auto* mesh = std::get_if<MeshShape>(&walls[t.wall[c]].shape);
      if (t.slot_start[c + 1] - t.slot_start[c] != (mesh ? kMeshSlots : 1))
        fail("a wall contact of the wrong slot count");
      for (std::uint32_t k = t.triangle_start[c]; k < t.triangle_start[c + 1]; ++k)
        if (!mesh || t.triangles[k] >= mesh->mesh.triangles.size())
          fail("a wall contact names a triangle that does not exist");
    }
    for (std::size_t s = 0; s < n; ++s)
      for (std::uint32_t c = t.sphere_start[s]; c < t.sphere_start[s + 1]; ++c)
        if (t.sphere[c] != s) fail("wall contact index out of order");
  }
}

std::string World::load_state(const std::string& path) {
  if (exchange_) throw InputError(path + ": a state file cannot yet be loaded into one part of a decomposed specimen");
  StateFile file(path);
  Reader& r = file.reader;
  const std::uint32_t version = file.version;
  std::string note;
  if (version >= 2) r.text(note, kNoteLimit);
  std::uint64_t count = 0;
  r.value(count);
  if (count > std::numeric_limits<std::uint16_t>::max())  // material indices are 16-bit
    throw InputError(path + ": corrupt state file (" + std::to_string(count) + " materials)");
  // A file before version 3 does not hold the rolling lever: it was the World's
  // setting then, and the configuration that wrote the file is the one loading it
  // (resume checks), so each material keeps the lever this World was configured with.
  const std::vector<Material> configured = materials;
  materials.assign(count, Material{});
  for (std::size_t k = 0; k < materials.size(); ++k) {
    if (version < 3 && k < configured.size()) materials[k].rolling_limit_radius = configured[k].rolling_limit_radius;
    material_fields(r, materials[k], version);
  }
  r.value(count);
  if (count != walls.size())
    throw InputError(path + ": the state holds " + std::to_string(count) + " walls, this setup has " +
                     std::to_string(walls.size()) + "; load it into the configuration that wrote it");
  for (Wall& wall : walls) wall_fields(r, wall);
  radius_growth_ = 0.0;
  wall_grid_radius_ = -1.0;                              // none saved: the grids of the loaded radii
  settings.morton_cells = MortonCells::box_proportions;  // a file before version 6
  state_fields(r, version);
  if (version < 5) clumps = Clumps{};  // a file of spheres only
  if (settings.morton_cells != MortonCells::box_proportions && settings.morton_cells != MortonCells::near_cubes)
    throw InputError(path + ": corrupt state file (Morton cells " +
                     std::to_string(static_cast<int>(settings.morton_cells)) + ")");
  if (version >= 2) r.verify_checksum();
  check_loaded_state(path);
  pairs.set_domain(domain);
  validate();
  build_laws();
  build_wall_grids(wall_grid_radius_);
#ifdef _OPENMP
  if (settings.threads > 0) omp_set_num_threads(settings.threads);
#endif
  prepared_ = true;
  return note;
}

// The file read through once for its checksum, its records not parsed: what `check`
// can afford for a specimen of any size.
std::string World::verified_state_note(const std::string& path) {
  StateFile file(path);
  Reader& r = file.reader;
  const std::uint32_t version = file.version;
  if (version < 2) return {};  // no note and no checksum to check
  std::string note;
  r.text(note, kNoteLimit);
  constexpr std::uint64_t kChecksumBytes = sizeof(std::uint64_t);
  std::uint64_t left = r.remaining();
  if (left < kChecksumBytes) throw InputError(path + ": state file is truncated (no checksum)");
  left -= kChecksumBytes;
  std::vector<char> chunk(1 << 20);
  while (left > 0) {
    const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(left, chunk.size()));
    r.bytes(chunk.data(), n);
    left -= n;
  }
  r.verify_checksum();
  return note;
}

}  // namespace sandwall
