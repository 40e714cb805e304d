#include "sandwall/particles/clump_template.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "sandwall/core/error.hpp"

namespace sandwall {

namespace {

void check_members(const std::vector<ClumpMember>& members) {
  if (members.empty()) throw InputError("clump template: no member spheres");
  for (std::size_t i = 0; i < members.size(); ++i) {
    const ClumpMember& m = members[i];
    if (!(m.radius > 0.0) || !std::isfinite(m.radius) || !is_finite(m.offset))
      throw InputError(
          fmt::format("clump template: member {} has radius {:.6g} m at ({:.6g}, {:.6g}, {:.6g}) m: "
                      "a positive, finite radius at a finite place",
                      i + 1, m.radius, m.offset.x, m.offset.y, m.offset.z));
  }
  for (std::size_t i = 0; i < members.size(); ++i)
    for (std::size_t j = 0; j < members.size(); ++j) {
      if (i == j) continue;
      const double d = norm(members[i].offset - members[j].offset);
      if (d + members[i].radius <= members[j].radius)
        throw InputError(
            fmt::format("clump template: member {} lies wholly inside member {} (it adds nothing to "
                        "the shape); remove it",
                        i + 1, j + 1));
    }
  // One body: every member reached from the first through members that touch (overlap
  // or meet), as a grain of one piece must be.
  std::vector<bool> reached(members.size(), false);
  std::vector<std::size_t> todo{0};
  reached[0] = true;
  while (!todo.empty()) {
    const std::size_t i = todo.back();
    todo.pop_back();
    for (std::size_t j = 0; j < members.size(); ++j)
      if (!reached[j] && norm(members[i].offset - members[j].offset) <= members[i].radius + members[j].radius) {
        reached[j] = true;
        todo.push_back(j);
      }
  }
  for (std::size_t j = 0; j < members.size(); ++j)
    if (!reached[j])
      throw InputError(
          fmt::format("clump template: member {} touches none of the members that make the body "
                      "with member 1: a clump is one piece",
                      j + 1));
}

}  // namespace

ClumpTemplate ClumpTemplate::from_members(const std::vector<ClumpMember>& members, int lines) {
  check_members(members);
  const UnionMassProperties p = union_mass_properties(members, lines);
  const SymmetricEigen axes = symmetric_eigen(p.inertia);
  ClumpTemplate t;
  t.volume = p.volume;
  t.principal_inertia = axes.values;
  t.equivalent_diameter = std::cbrt(6.0 * p.volume / std::numbers::pi);
  t.centroid = p.centroid;
  t.rotation = axes.vectors;
  const Matrix3& r = axes.vectors;
  for (const ClumpMember& m : members) {
    const Vec3 d = m.offset - p.centroid;  // x_body = Rᵀ·(x − c)
    t.members.push_back({{r[0][0] * d.x + r[1][0] * d.y + r[2][0] * d.z, r[0][1] * d.x + r[1][1] * d.y + r[2][1] * d.z,
                          r[0][2] * d.x + r[1][2] * d.y + r[2][2] * d.z},
                         m.radius});
  }
  return t;
}

double ClumpTemplate::bounding_radius() const {
  double r = 0.0;
  for (const ClumpMember& m : members) r = std::max(r, norm(m.offset) + m.radius);
  return r;
}

Quaternion ClumpTemplate::orientation() const {
  const Matrix3& m = rotation;
  const double trace = m[0][0] + m[1][1] + m[2][2];
  Quaternion q;
  if (trace > 0.0) {
    const double s = 2.0 * std::sqrt(trace + 1.0);
    q = {0.25 * s, {(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s}};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    q = {(m[2][1] - m[1][2]) / s, {0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s}};
  } else if (m[1][1] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    q = {(m[0][2] - m[2][0]) / s, {(m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s}};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    q = {(m[1][0] - m[0][1]) / s, {(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s}};
  }
  const double n = std::sqrt(q.w * q.w + norm2(q.v));
  return {q.w / n, (1.0 / n) * q.v};
}

double ClumpTemplate::union_share() const {
  double sum = 0.0;
  for (const ClumpMember& m : members) sum += 4.0 / 3.0 * std::numbers::pi * m.radius * m.radius * m.radius;
  return volume / sum;
}

}  // namespace sandwall
