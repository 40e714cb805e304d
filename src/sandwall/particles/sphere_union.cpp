#include "sandwall/particles/sphere_union.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace sandwall {
namespace {

constexpr double kPi = std::numbers::pi;

// A solid's raw moments about a reference point: ∫1, ∫x, ∫x xᵀ (x from the point).
struct RawMoments {
  double volume = 0.0;
  Vec3 first;
  Matrix3 second{};

  void add(const RawMoments& o, double sign) {
    volume += sign * o.volume;
    first += sign * o.first;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) second[i][j] += sign * o.second[i][j];
  }
};

// The raw moments of a solid of revolution about axis n through c, from its moments
// along the axis — V, ∫z, ∫z², ∫ρ² with z along n from c and ρ the distance from the
// axis: x = c + z·n + w (w ⊥ n), ∫w = 0 and ∫w wᵀ = ½∫ρ²·(1 − n nᵀ).
RawMoments solid_of_revolution(const Vec3& c, const Vec3& n, double v, double mz, double mzz, double mrr) {
  RawMoments m;
  m.volume = v;
  m.first = v * c + mz * n;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m.second[i][j] = v * c[i] * c[j] + mz * (c[i] * n[j] + n[i] * c[j]) + (mzz - 0.5 * mrr) * n[i] * n[j] +
                       (i == j ? 0.5 * mrr : 0.0);
  return m;
}

// The part of the ball of radius r about c beyond the plane z = z0 along n (z0 taken
// within [−r, r]): the slice at z is a disc of radius² r² − z², so V = π∫(r² − z²)dz,
// ∫z = π∫z(r² − z²)dz, ∫z² = π∫z²(r² − z²)dz and ∫ρ² = π/2·∫(r² − z²)²dz over [z0, r].
RawMoments cap(const Vec3& c, const Vec3& n, double r, double z0) {
  z0 = std::clamp(z0, -r, r);
  const double r2 = r * r;
  const auto between = [&](auto f) { return f(r) - f(z0); };
  const double v = kPi * between([&](double z) { return r2 * z - z * z * z / 3.0; });
  const double mz = kPi * between([&](double z) { return 0.5 * r2 * z * z - 0.25 * z * z * z * z; });
  const double mzz = kPi * between([&](double z) { return r2 * z * z * z / 3.0 - std::pow(z, 5) / 5.0; });
  const double mrr =
      0.5 * kPi * between([&](double z) { return r2 * r2 * z - 2.0 * r2 * z * z * z / 3.0 + std::pow(z, 5) / 5.0; });
  return solid_of_revolution(c, n, v, mz, mzz, mrr);
}

// The union's properties from its raw moments about `origin`: the centroid, and the
// inertia I = tr(C)·1 − C of the second moments about it, C = ∫x xᵀ − V·x̄ x̄ᵀ.
UnionMassProperties from_raw(const RawMoments& m, const Vec3& origin) {
  UnionMassProperties p;
  p.volume = m.volume;
  if (!(m.volume > 0.0)) return p;
  const Vec3 c = (1.0 / m.volume) * m.first;
  Matrix3 cc{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cc[i][j] = m.second[i][j] - m.volume * c[i] * c[j];
  const double trace = cc[0][0] + cc[1][1] + cc[2][2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.inertia[i][j] = (i == j ? trace : 0.0) - cc[i][j];
  p.centroid = origin + c;
  return p;
}

bool overlap(const ClumpMember& a, const ClumpMember& b) { return norm(a.offset - b.offset) < a.radius + b.radius; }

// The spheres less their lenses, about the first member's centre (so that the moments
// of members given far from the origin do not cancel).
UnionMassProperties exact_union(const std::vector<ClumpMember>& members) {
  const Vec3 origin = members[0].offset;
  RawMoments sum;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const Vec3 ci = members[i].offset - origin;
    const double r = members[i].radius;
    const double second = 4.0 * kPi * std::pow(r, 5) / 15.0;  // ∫x_k² of a ball about its centre
    RawMoments ball = solid_of_revolution(ci, {0, 0, 1}, 4.0 / 3.0 * kPi * r * r * r, 0.0, second, 2.0 * second);
    sum.add(ball, 1.0);
    for (std::size_t j = i + 1; j < members.size(); ++j) {
      if (!overlap(members[i], members[j])) continue;
      // The lens: beyond the plane of the two spheres' intersection circle, at a_i from
      // c_i along n (d² + r_i² − r_j² over 2d), the cap of each sphere towards the other.
      const Vec3 cj = members[j].offset - origin;
      const double d = norm(cj - ci), rj = members[j].radius;
      if (d + std::min(r, rj) <= std::max(r, rj)) {
        // One inside the other (a shape from_members refuses; a file may hold it): the
        // lens is the smaller ball.
        const double rs = std::min(r, rj), s2 = 4.0 * kPi * std::pow(rs, 5) / 15.0;
        sum.add(solid_of_revolution(r < rj ? ci : cj, {0, 0, 1}, 4.0 / 3.0 * kPi * rs * rs * rs, 0.0, s2, 2.0 * s2),
                -1.0);
        continue;
      }
      const Vec3 n = (1.0 / d) * (cj - ci);
      const double a_i = (d * d + r * r - rj * rj) / (2.0 * d);
      sum.add(cap(ci, n, r, a_i), -1.0);
      sum.add(cap(cj, -n, rj, d - a_i), -1.0);
    }
  }
  return from_raw(sum, origin);
}

}  // namespace

bool overlaps_are_pairwise(const std::vector<ClumpMember>& members) {
  const std::size_t n = members.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!overlap(members[i], members[j])) continue;
      for (std::size_t k = j + 1; k < n; ++k)
        if (overlap(members[i], members[k]) && overlap(members[j], members[k])) return false;
    }
  return true;
}

UnionMassProperties union_mass_properties(const std::vector<ClumpMember>& members, int lines) {
  if (members.empty()) return {};
  if (overlaps_are_pairwise(members)) return exact_union(members);
  return integrated_union_mass_properties(members, lines);
}

UnionMassProperties integrated_union_mass_properties(const std::vector<ClumpMember>& members, int lines) {
  if (members.empty()) return {};
  const Vec3 origin = members[0].offset;
  double x_lo = 1e300, y_lo = 1e300, x_hi = -1e300, y_hi = -1e300;
  for (const ClumpMember& m : members) {
    const Vec3 c = m.offset - origin;
    x_lo = std::min(x_lo, c.x - m.radius);
    y_lo = std::min(y_lo, c.y - m.radius);
    x_hi = std::max(x_hi, c.x + m.radius);
    y_hi = std::max(y_hi, c.y + m.radius);
  }
  const double hx = (x_hi - x_lo) / lines, hy = (y_hi - y_lo) / lines, cell = hx * hy;
  // Raw moments of the union: ∫1, ∫x, ∫y, ∫z, ∫x², ∫y², ∫z², ∫xy, ∫xz, ∫yz.
  double v = 0, sx = 0, sy = 0, sz = 0, sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  std::vector<std::pair<double, double>> chords;
  for (int i = 0; i < lines; ++i) {
    const double x = x_lo + (i + 0.5) * hx;
    for (int j = 0; j < lines; ++j) {
      const double y = y_lo + (j + 0.5) * hy;
      chords.clear();
      for (const ClumpMember& m : members) {
        const Vec3 c = m.offset - origin;
        const double rho2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
        if (rho2 >= m.radius * m.radius) continue;
        const double half = std::sqrt(m.radius * m.radius - rho2);
        chords.emplace_back(c.z - half, c.z + half);
      }
      if (chords.empty()) continue;
      std::sort(chords.begin(), chords.end());
      // The union of the chords, interval by interval: ∫dz, ∫z dz, ∫z² dz over each.
      double length = 0, first = 0, second = 0;
      double a = chords[0].first, b = chords[0].second;
      auto close = [&] {
        length += b - a;
        first += 0.5 * (b * b - a * a);
        second += (b * b * b - a * a * a) / 3.0;
      };
      for (std::size_t k = 1; k < chords.size(); ++k) {
        if (chords[k].first > b) {
          close();
          a = chords[k].first;
          b = chords[k].second;
        } else {
          b = std::max(b, chords[k].second);
        }
      }
      close();
      v += length;
      sx += x * length;
      sy += y * length;
      sz += first;
      sxx += x * x * length;
      syy += y * y * length;
      szz += second;
      sxy += x * y * length;
      sxz += x * first;
      syz += y * first;
    }
  }
  RawMoments m;
  m.volume = v * cell;
  m.first = {sx * cell, sy * cell, sz * cell};
  m.second = {{{sxx * cell, sxy * cell, sxz * cell},
               {sxy * cell, syy * cell, syz * cell},
               {sxz * cell, syz * cell, szz * cell}}};
  return from_raw(m, origin);
}

}  // namespace sandwall
