#include "sandwall/walls/wall_contact_table.hpp"

#include <algorithm>

#include "sandwall/contact/pair_table.hpp"

namespace sandwall {

std::size_t WallContactTable::touching_count() const {
  return static_cast<std::size_t>(
      std::count_if(feature.begin(), feature.end(), [](std::uint32_t f) { return f != kNoFeature; }));
}

void WallContactTable::rebuild(const std::vector<WallCandidate>& candidates, std::size_t sphere_count) {
  WallContactTable next;
  next.slot_start.push_back(0);
  next.triangle_start.push_back(0);
  std::size_t old = 0;
  for (const WallCandidate& c : candidates) {
    next.sphere.push_back(c.sphere);
    next.wall.push_back(c.wall);
    next.triangles.insert(next.triangles.end(), c.triangles.begin(), c.triangles.end());
    next.triangle_start.push_back(static_cast<std::uint32_t>(next.triangles.size()));
    const std::size_t first_slot = next.feature.size();
    next.feature.resize(first_slot + c.slots, kNoFeature);
    next.history.resize(first_slot + c.slots);
    next.slot_start.push_back(static_cast<std::uint32_t>(next.feature.size()));

    // Old candidates are sorted the same way: advance to (sphere, wall) and copy its slots.
    const auto key = (static_cast<std::uint64_t>(c.sphere) << 32) | c.wall;
    while (old < sphere.size() && ((static_cast<std::uint64_t>(sphere[old]) << 32) | wall[old]) < key) ++old;
    if (old < sphere.size() && ((static_cast<std::uint64_t>(sphere[old]) << 32) | wall[old]) == key) {
      const std::size_t n = std::min<std::size_t>(c.slots, slot_start[old + 1] - slot_start[old]);
      for (std::size_t s = 0; s < n; ++s) {
        next.feature[first_slot + s] = feature[slot_start[old] + s];
        next.history[first_slot + s] = history[slot_start[old] + s];
      }
    }
  }
  const std::size_t slots = next.feature.size();
  next.force_on_wall.assign(slots, Vec3{});
  next.torque_on_sphere.assign(slots, Vec3{});
  next.moment_on_wall.assign(slots, Vec3{});
  next.contact_point.assign(slots, Vec3{});
  next.normal_stiffness.assign(slots, 0.0);
  next.index_spheres(sphere_count);
  *this = std::move(next);
}

void WallContactTable::index_spheres(std::size_t sphere_count) {
  sphere_start.assign(sphere_count + 1, 0);
  for (std::uint32_t s : sphere) ++sphere_start[s + 1];
  for (std::size_t s = 0; s < sphere_count; ++s) sphere_start[s + 1] += sphere_start[s];
}

void WallContactTable::renumber_spheres(const std::vector<std::uint32_t>& new_index) {
  // (new sphere, wall) of each kept candidate; a sphere's candidates keep their
  // wall order, so a stable sort by the new sphere restores the table's order.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
  for (std::size_t c = 0; c < sphere.size(); ++c) {
    const std::uint32_t s = new_index[sphere[c]];
    if (s != kRemovedSphere)
      order.emplace_back((static_cast<std::uint64_t>(s) << 32) | wall[c], static_cast<std::uint32_t>(c));
  }
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  WallContactTable next;
  next.slot_start.push_back(0);
  next.triangle_start.push_back(0);
  for (const auto& [key, c] : order) {
    next.sphere.push_back(static_cast<std::uint32_t>(key >> 32));
    next.wall.push_back(wall[c]);
    next.triangles.insert(next.triangles.end(), triangles.begin() + triangle_start[c],
                          triangles.begin() + triangle_start[c + 1]);
    next.triangle_start.push_back(static_cast<std::uint32_t>(next.triangles.size()));
    next.feature.insert(next.feature.end(), feature.begin() + slot_start[c], feature.begin() + slot_start[c + 1]);
    next.history.insert(next.history.end(), history.begin() + slot_start[c], history.begin() + slot_start[c + 1]);
    next.slot_start.push_back(static_cast<std::uint32_t>(next.feature.size()));
  }
  *this = std::move(next);
}

}  // namespace sandwall
