#include "sandwall/contact/pair_table.hpp"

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

// The column for the new rows: row p takes old row from[p], a new pair zero.
// Assigned over the old column, so only one column is ever held twice.
template <class T>
void carry(std::vector<T>& column, const std::vector<std::uint32_t>& from) {
  std::vector<T> carried(from.size(), T{});
  for (std::size_t p = 0; p < from.size(); ++p)
    if (from[p] != kNewRow) carried[p] = column[from[p]];
  column = std::move(carried);
}

}  // namespace

void PairTable::rebuild(const std::vector<NeighborPair>& pairs, std::size_t sphere_count) {
  const std::size_t n = pairs.size();
  // The next force pass rewrites every force: they are freed first, and the history
  // is carried over one column at a time, so that a rebuild's peak memory stays
  // close to the table's own size.
  force_on_second = {};
  torque_on_first = {};
  torque_on_second = {};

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
    carry(c->x, from);
    carry(c->y, from);
    carry(c->z, from);
  }
  carry(history.twisting_moment, from);
  carry(touching, from);
  first.resize(n);
  second.resize(n);
  image.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    first[p] = pairs[p].first;
    second[p] = pairs[p].second;
    image[p] = pairs[p].image;
  }
  first.shrink_to_fit();
  second.shrink_to_fit();
  image.shrink_to_fit();
  force_on_second.assign(n, Vec3{});
  torque_on_first.assign(n, Vec3{});
  torque_on_second.assign(n, Vec3{});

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
  second_pairs.resize(n);
  std::vector<std::uint32_t> fill(second_start.begin(), second_start.end() - 1);
  for (std::size_t p = 0; p < n; ++p) second_pairs[fill[second[p]]++] = static_cast<std::uint32_t>(p);
}

void PairTable::remove_spheres(const std::vector<std::uint32_t>& new_index) {
  std::size_t kept = 0;
  for (std::size_t p = 0; p < first.size(); ++p) {
    const std::uint32_t a = new_index[first[p]], b = new_index[second[p]];
    if (a == kRemovedSphere || b == kRemovedSphere) continue;
    first[kept] = a;
    second[kept] = b;
    image[kept] = image[p];
    history.set(kept, history.get(p));
    touching[kept] = touching[p];
    ++kept;
  }
  for (auto* v : {&first, &second}) v->resize(kept);
  image.resize(kept);
  history.resize(kept);
  touching.resize(kept);
}

}  // namespace sandwall
