// SlabDecomposition: the specimen cut into slabs along x, one per rank
// (docs/engine.md "Domain decomposition"). Rank r owns the spheres whose centre lies
// in [cut[r], cut[r+1]); the outer cuts are ±∞, so every sphere has one owner
// wherever it goes. A rank also holds as ghosts the spheres within `halo` of its
// slab — with halo = 2·R_max + skin, every partner a neighbour list can give one of
// its own spheres.
#pragma once

#include <vector>

#include "sandwall/core/vec3.hpp"

namespace sandwall {

class SlabDecomposition {
 public:
  // Cuts that give every slab the same number of centres (± 1): each inner cut
  // halfway between the centres on either side of it, in the order of x.
  static SlabDecomposition balanced(const std::vector<Vec3>& centres, int parts);
  // Cuts that give every slab the same total `weight` (one per centre, positive: the
  // measured cost of its sphere), each cut halfway between the centres on either side.
  static SlabDecomposition weighted(const std::vector<Vec3>& centres, const std::vector<double>& weight, int parts);

  int parts() const { return static_cast<int>(cuts_.size()) - 1; }
  const std::vector<double>& cuts() const { return cuts_; }  // m, parts() + 1 values
  int owner(double x) const;
  // The ranks whose slab, widened by `halo` on both sides, contains x: the owner and
  // those that hold the sphere as a ghost, ascending.
  void holders(double x, double halo, std::vector<int>& out) const;

 private:
  std::vector<double> cuts_;
};

}  // namespace sandwall
