// WallContactTable: the persistent sphere–wall contact table, keyed by
// (sphere, wall, feature). A candidate is a (sphere, wall) pair found in reach at the
// last rebuild; it owns a fixed number of contact slots (one for a plane, up to
// kMeshSlots for a mesh, docs/physics.md: one contact per distinct feature). A slot holds
// the feature it is attached to and that contact's history. Candidates are sorted by
// (sphere, wall), so gathering per sphere and reducing per wall in candidate order
// is deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "sandwall/contact/kinematics.hpp"

namespace sandwall {

inline constexpr int kMeshSlots = 4;
inline constexpr std::uint32_t kNoFeature = 0xffffffffu;

struct WallCandidate {
  std::uint32_t sphere = 0;
  std::uint32_t wall = 0;
  std::vector<std::uint32_t> triangles;  // mesh walls: triangles in reach
  int slots = 1;
};

struct WallContactTable {
  std::vector<std::uint32_t> sphere;
  std::vector<std::uint32_t> wall;
  std::vector<std::uint32_t> slot_start;      // slots of candidate c: [slot_start[c], slot_start[c+1])
  std::vector<std::uint32_t> triangle_start;  // triangles of candidate c in `triangles`
  std::vector<std::uint32_t> triangles;
  std::vector<std::uint32_t> sphere_start;  // candidates of sphere s: [sphere_start[s], sphere_start[s+1])

  // Per slot.
  std::vector<std::uint32_t> feature;  // kNoFeature while the slot is free
  std::vector<ContactHistory> history;
  std::vector<Vec3> force_on_wall;       // N
  std::vector<Vec3> torque_on_sphere;    // N·m
  std::vector<Vec3> moment_on_wall;      // N·m, about the wall's reference point
  std::vector<Vec3> contact_point;       // m
  std::vector<double> normal_stiffness;  // N/m

  std::size_t candidate_count() const { return sphere.size(); }
  std::size_t slot_count() const { return feature.size(); }
  std::size_t touching_count() const;

  // Replaces the candidates (sorted by (sphere, wall)), carrying the slots of every
  // (sphere, wall) present before.
  void rebuild(const std::vector<WallCandidate>& candidates, std::size_t sphere_count);
  // Derives the per-sphere index of candidates already in place (sorted by (sphere,
  // wall)) over `sphere_count` spheres (PairTable::index_spheres).
  void index_spheres(std::size_t sphere_count);

  // Renumbers the candidates' spheres (new_index as in PairTable::renumber_spheres:
  // kRemovedSphere drops a sphere's candidates) and sorts them by (sphere, wall)
  // again, keeping every kept slot's feature and history; the per-sphere index is
  // stale until the next rebuild.
  void renumber_spheres(const std::vector<std::uint32_t>& new_index);
};

}  // namespace sandwall
