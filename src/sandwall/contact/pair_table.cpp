#include "sandwall/contact/pair_table.hpp"

#include <algorithm>
#include <numeric>

namespace sandwall {

std::size_t PairTable::touching_count() const {
  return static_cast<std::size_t>(std::accumulate(touching.begin(), touching.end(), std::size_t{0}));
}

void PairTable::set_domain(const Domain& domain) {
  for (int code = 0; code < kImageCount; ++code)
    image_shifts[code] = domain.image_shift(static_cast<std::uint8_t>(code));
  periodic = domain.any_periodic();
}

namespace {

constexpr std::uint32_t kNewRow = 0xffffffffu;

// Makes room for n rows without the doubling of a growing vector (a column is a
// few bytes a pair, its doubling up to that again): a buffer that must grow takes
// a sixteenth more, so that a slowly growing list stops reallocating.
template <class T>
void reserve_rows(std::vector<T>& column, std::size_t n) {
  if (column.capacity() >= n) return;
  std::vector<T> grown;
  grown.reserve(n + n / 16);
  grown.assign(column.begin(), column.end());
  column.swap(grown);
}

// The column for the new rows: row p takes old row from[p], a new pair zero.
// Written into `spare` and swapped with the column, so that the old column's
// buffer is the spare of the next one: the columns and the spare keep passing the
// same buffers round from rebuild to rebuild. Allocating each carried column
// afresh instead left the heap a column's size larger at every rebuild (freed
// buffers a little too small for the next, slightly longer, list).
template <class T>
void carry(std::vector<T>& column, const std::vector<std::uint32_t>& from, std::vector<T>& spare) {
  if (spare.capacity() < from.size()) spare = std::vector<T>();
  reserve_rows(spare, from.size());
  spare.assign(from.size(), T{});
  for (std::size_t p = 0; p < from.size(); ++p)
    if (from[p] != kNewRow) spare[p] = column[from[p]];
  column.swap(spare);
}

}  // namespace

void PairTable::drop_forces() {
  // Assigned from empty vectors: `= {}` would pick the initializer-list
  // assignment, which keeps the capacity.
  force_on_second = CacheLineVector<Vec3>();
  torque_on_first = CacheLineVector<Vec3>();
  torque_on_second = CacheLineVector<Vec3>();
}

void PairTable::rebuild(std::vector<NeighborPair> pairs, std::size_t sphere_count) {
  const std::size_t n = pairs.size();
  // The next force pass rewrites every force: they are freed first (if the caller
  // has not, see drop_forces), and the history is carried over one column at a
  // time, so that a rebuild's peak memory stays below the table's own size.
  drop_forces();

  // Both lists are sorted by (first, second): a linear merge finds each new row's
  // old row, and the history of every pair present in both is carried.
  std::vector<std::uint32_t> from(n, kNewRow);
  std::size_t old = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const auto key = (static_cast<std::uint64_t>(pairs[p].first) << 32) | pairs[p].second;
    while (old < first.size() && ((static_cast<std::uint64_t>(first[old]) << 32) | second[old]) < key) ++old;
    if (old < first.size() && ((static_cast<std::uint64_t>(first[old]) << 32) | second[old]) == key)
      from[p] = static_cast<std::uint32_t>(old);
  }
  for (Vec3Columns* c : {&history.shear_force, &history.rolling_moment, &history.previous_normal}) {
    carry(c->x, from, spare_column);
    carry(c->y, from, spare_column);
    carry(c->z, from, spare_column);
  }
  carry(history.twisting_moment, from, spare_column);
  std::vector<std::uint8_t> spare_flags;
  carry(touching, from, spare_flags);
  reserve_rows(first, n);
  reserve_rows(second, n);
  reserve_rows(image, n);
  first.resize(n);
  second.resize(n);
  image.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    first[p] = pairs[p].first;
    second[p] = pairs[p].second;
    image[p] = pairs[p].image;
  }
  pairs = std::vector<NeighborPair>();  // before the force rows take its place
  force_on_second.assign(n, Vec3{});
  torque_on_first.assign(n, Vec3{});
  torque_on_second.assign(n, Vec3{});

  index_spheres(sphere_count);
}

void PairTable::index_spheres(std::size_t sphere_count) {
  ++index_generation;
  const std::size_t n = size();
  first_start.assign(sphere_count + 1, 0);
  second_start.assign(sphere_count + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    ++first_start[first[p] + 1];
    ++second_start[second[p] + 1];
  }
  for (std::size_t s = 0; s < sphere_count; ++s) {
    first_start[s + 1] += first_start[s];
    second_start[s + 1] += second_start[s];
  }
  reserve_rows(second_pairs, n);
  second_pairs.resize(n);
  std::vector<std::uint32_t> fill(second_start.begin(), second_start.end() - 1);
  for (std::size_t p = 0; p < n; ++p) second_pairs[fill[second[p]]++] = static_cast<std::uint32_t>(p);
}

void PairTable::renumber_spheres(const std::vector<std::uint32_t>& new_index) {
  ++index_generation;
  struct Row {
    std::uint64_t key;
    std::uint32_t from;
    bool turned;
  };
  std::vector<Row> rows;
  rows.reserve(first.size());
  bool sorted = true;
  for (std::size_t p = 0; p < first.size(); ++p) {
    std::uint32_t a = new_index[first[p]], b = new_index[second[p]];
    if (a == kRemovedSphere || b == kRemovedSphere) continue;
    const bool turned = a > b;
    if (turned) std::swap(a, b);
    const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
    sorted = sorted && (rows.empty() || rows.back().key < key);
    rows.push_back({key, static_cast<std::uint32_t>(p), turned});
  }
  if (!sorted) std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.key < y.key; });

  PairTable next;
  next.image_shifts = image_shifts;
  next.periodic = periodic;
  next.first.resize(rows.size());
  next.second.resize(rows.size());
  next.image.resize(rows.size());
  next.touching.resize(rows.size());
  next.history.resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    next.first[k] = static_cast<std::uint32_t>(r.key >> 32);
    next.second[k] = static_cast<std::uint32_t>(r.key & 0xffffffffu);
    next.touching[k] = touching[r.from];
    ContactHistory h = history.get(r.from);
    std::uint8_t code = image[r.from];
    if (r.turned) {
      // Seen from the other sphere: the force and moment on the new B are minus those
      // on the old B, the normal is reversed, the twist about it keeps its sign, and
      // the image of the new B relative to the new A is the opposite shift.
      // As 0 − v, not −v: a zero stays +0. A column the law has no use for (rolling
      // without rolling resistance) is +0 from the rebuild on, and the force pass
      // leaves it or rewrites it as +0 depending on where a row falls in its blocks
      // (which depends on the table's length: a part of a decomposed specimen, the
      // thread count); a −0 there would make the state files differ in it.
      h.shear_force = Vec3{} - h.shear_force;
      h.rolling_moment = Vec3{} - h.rolling_moment;
      h.previous_normal = Vec3{} - h.previous_normal;
      code = static_cast<std::uint8_t>(kImageCount - 1 - code);
    }
    next.image[k] = code;
    next.history.set(k, h);
  }
  next.spare_column = std::move(spare_column);
  *this = std::move(next);
}

}  // namespace sandwall
