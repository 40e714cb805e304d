// ClumpTemplate: the shape of a rigid clump of overlapping spheres (docs/engine.md
// "Clumps") — its members in the body frame, and the mass properties of their union
// per unit density: volume, centroid, principal moments of inertia. The union, not the
// sum: overlapping members would otherwise count their lens twice.
//
// The union's properties are those of particles/sphere_union.hpp: exact where no
// point lies inside three members, a line integral to a few 1e-6 otherwise. Computed
// once a template, never in a step.
#pragma once

#include <array>
#include <vector>

#include "sandwall/core/quaternion.hpp"
#include "sandwall/core/symmetric_eigen.hpp"
#include "sandwall/core/vec3.hpp"
#include "sandwall/particles/sphere_union.hpp"

namespace sandwall {

struct ClumpTemplate {
  // In the body frame: the origin at the union's centroid, the axes its principal axes.
  std::vector<ClumpMember> members;
  double volume = 0.0;                        // m³, of the union
  std::array<double, 3> principal_inertia{};  // m⁵ per unit density, ascending, about the body axes
  // m, (6V/π)^(1/3): the diameter of the sphere of the union's volume, the size a grain
  // size distribution gives a clump (docs/engine.md "Clumps").
  double equivalent_diameter = 0.0;
  // The body frame in the frame the members were given in: x_given = centroid + R·x_body.
  Vec3 centroid;
  Matrix3 rotation{};

  // The template of members given in any frame. InputError for no member, a radius
  // that is not positive and finite, a member wholly inside another (it adds nothing),
  // or members that do not make one body (a member touching none of the others').
  // `lines`: the line integral's resolution, where three members overlap pairwise.
  static ClumpTemplate from_members(const std::vector<ClumpMember>& members, int lines = 800);

  // m, the radius of the smallest sphere about the centroid that holds every member.
  double bounding_radius() const;
  // The rotation of `rotation` (body → the frame the members were given in) as a unit
  // quaternion (Shepperd's method, stable for any angle): the orientation a body of
  // this template has where its members stand as they were given.
  Quaternion orientation() const;
  // -, the union's volume over the sum of its members' (≤ 1): the share of its own
  // volume a member counts where a volume is summed over spheres (a cell's void ratio,
  // cell_average.hpp), which gives every overlap's lens to its members in proportion.
  double union_share() const;
};

}  // namespace sandwall
