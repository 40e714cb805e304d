// The mass properties of a union of overlapping spheres (a clump's shape, docs/engine.md
// "Clumps") per unit density: volume, centroid, inertia tensor. The union, not the sum:
// overlapping spheres would otherwise count their lens twice.
//
// Exact where no point lies inside three of the spheres (every 2- and chain-like
// 3-sphere clump): the union is the spheres less the lens of each overlapping pair, a
// lens is two spherical caps, and a cap's volume and moments are polynomials in its
// height. Otherwise integrated along lines parallel to z: on each line the spheres'
// chords are intervals, merged into the union's, over which 1, z and z² integrate in
// closed form; the lines sit at the midpoints of an n × n grid over the union's
// bounding rectangle in (x, y), and the only error is the midpoint rule's at the
// silhouette's edges — it falls as n^-2: 8e-6 of the volume and 2e-5 of the moments at
// n = 400, 3e-6 and 5e-6 at the default n = 800 (a few milliseconds a shape; measured
// against the closed forms, sphere_union_test.cpp).
#pragma once

#include <vector>

#include "sandwall/core/symmetric_eigen.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

struct ClumpMember {
  Vec3 offset;          // m, the member's centre
  double radius = 0.0;  // m
};

// The union's mass properties per unit density, in the frame its members were given in.
struct UnionMassProperties {
  double volume = 0.0;  // m³
  Vec3 centroid;        // m
  Matrix3 inertia{};    // m⁵, the inertia tensor about the centroid per unit density
};

// Whether no point lies inside three of `members` — tested conservatively: no three
// of them overlap pairwise — so that the union is exactly the spheres less their lenses.
bool overlaps_are_pairwise(const std::vector<ClumpMember>& members);

// The union of `members`: exact where overlaps_are_pairwise, otherwise integrated on
// `lines` × `lines` lines along z (see above). No member may lie wholly inside another
// (ClumpTemplate::from_members refuses such shapes).
UnionMassProperties union_mass_properties(const std::vector<ClumpMember>& members, int lines = 800);

// The line integral alone, whatever the overlaps (the check of the exact form).
UnionMassProperties integrated_union_mass_properties(const std::vector<ClumpMember>& members, int lines);

}  // namespace sandwall
