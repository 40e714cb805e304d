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

void PairTable::rebuild(const std::vector<NeighborPair>& pairs, std::size_t sphere_count) {
  const std::size_t n = pairs.size();
  std::vector<std::uint32_t> new_first(n), new_second(n);
  std::vector<std::uint8_t> new_image(n);
  HistoryColumns new_history;
  new_history.resize(n);
  std::vector<std::uint8_t> new_touching(n, 0);

  // Both lists are sorted by (first, second): a linear merge carries the history.
  std::size_t old = 0;
  for (std::size_t p = 0; p < n; ++p) {
    new_first[p] = pairs[p].first;
    new_second[p] = pairs[p].second;
    new_image[p] = pairs[p].image;
    const auto key = (static_cast<std::uint64_t>(pairs[p].first) << 32) | pairs[p].second;
    while (old < first.size() && ((static_cast<std::uint64_t>(first[old]) << 32) | second[old]) < key) ++old;
    if (old < first.size() && ((static_cast<std::uint64_t>(first[old]) << 32) | second[old]) == key) {
      new_history.set(p, history.get(old));
      new_touching[p] = touching[old];
    }
  }
  first = std::move(new_first);
  second = std::move(new_second);
  image = std::move(new_image);
  history = std::move(new_history);
  touching = std::move(new_touching);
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
