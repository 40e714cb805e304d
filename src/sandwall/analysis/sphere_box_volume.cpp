#include "sandwall/analysis/sphere_box_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace sandwall {
namespace {

// ∫ √(r² − X²) dX.
double half_chord_integral(double r, double x) {
  const double s = std::sqrt(std::max(0.0, r * r - x * x));
  return 0.5 * (x * s + r * r * std::asin(std::clamp(x / r, -1.0, 1.0)));
}

// Area of the disk (radius r, centre 0) within X ≤ x, Y ≤ y. At abscissa X the disk
// spans |Y| ≤ s(X) = √(r² − X²); the part below y has length min(y, s) + s when
// y > −s. With a = √(r² − y²): for 0 ≤ y < r, the length is y + s for |X| < a and 2s
// beyond; for −r < y < 0, it is y + s for |X| < a and 0 beyond.
double quadrant_area(double r, double x, double y) {
  if (x <= -r || y <= -r) return 0.0;
  const double xm = std::min(x, r);
  const auto chord = [&](double lo, double hi) {  // ∫ s over [lo, hi] ∩ [−r, xm]
    hi = std::min(hi, xm);
    return hi > lo ? half_chord_integral(r, hi) - half_chord_integral(r, lo) : 0.0;
  };
  const auto length = [&](double lo, double hi) {
    hi = std::min(hi, xm);
    return hi > lo ? hi - lo : 0.0;
  };
  if (y >= r) return 2.0 * chord(-r, r);
  const double a = std::sqrt(r * r - y * y);
  if (y >= 0.0) return 2.0 * chord(-r, -a) + y * length(-a, a) + chord(-a, a) + 2.0 * chord(a, r);
  return y * length(-a, a) + chord(-a, a);
}

// 20-point Gauss–Legendre nodes and weights on [−1, 1] (positive half).
constexpr std::array<double, 10> kNodes{0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                                        0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                                        0.9639719272779138, 0.9931285991850949};
constexpr std::array<double, 10> kWeights{
    0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766, 0.1181945319615184,
    0.1019301198172404, 0.0832767415767048, 0.0626720483341091, 0.0406014298003869, 0.0176140071391521};

}  // namespace

double disk_rectangle_area(double r, double x0, double x1, double y0, double y1) {
  if (!(x1 > x0) || !(y1 > y0) || !(r > 0.0)) return 0.0;
  return quadrant_area(r, x1, y1) - quadrant_area(r, x0, y1) - quadrant_area(r, x1, y0) + quadrant_area(r, x0, y0);
}

double sphere_box_volume(const Vec3& c, double r, const Vec3& lower, const Vec3& upper) {
  const double x0 = lower.x - c.x, x1 = upper.x - c.x, y0 = lower.y - c.y, y1 = upper.y - c.y;
  const double z0 = std::max(lower.z - c.z, -r), z1 = std::min(upper.z - c.z, r);
  if (!(z1 > z0) || x1 <= -r || x0 >= r || y1 <= -r || y0 >= r) return 0.0;
  if (x0 <= -r && x1 >= r && y0 <= -r && y1 >= r) {  // whole slices: a spherical segment
    const auto f = [r](double z) { return std::numbers::pi * (r * r * z - z * z * z / 3.0); };
    return f(z1) - f(z0);
  }
  // Breakpoints: where the slice radius ρ(z) = √(r² − z²) equals the distance to a
  // side or a corner of the rectangle.
  std::vector<double> cuts{z0, z1};
  const auto add = [&](double d2) {
    if (d2 < r * r) {
      const double z = std::sqrt(r * r - d2);
      for (double s : {-z, z})
        if (s > z0 && s < z1) cuts.push_back(s);
    }
  };
  for (double x : {x0, x1}) add(x * x);
  for (double y : {y0, y1}) add(y * y);
  for (double x : {x0, x1})
    for (double y : {y0, y1}) add(x * x + y * y);
  std::sort(cuts.begin(), cuts.end());
  // On each piece z = mid + half·sin φ: A(z) behaves like (z − z_b)^{1/2} or ^{3/2}
  // at a breakpoint (a circle leaving a side), which the substitution makes smooth
  // in φ (dz = half·cos φ dφ).
  double volume = 0.0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]), half = 0.5 * (cuts[k + 1] - cuts[k]);
    if (half <= 0.0) continue;
    for (std::size_t q = 0; q < kNodes.size(); ++q)
      for (double sign : {-1.0, 1.0}) {
        const double phi = sign * 0.5 * std::numbers::pi * kNodes[q];
        const double z = mid + half * std::sin(phi);
        const double rho = std::sqrt(std::max(0.0, r * r - z * z));
        volume +=
            kWeights[q] * 0.5 * std::numbers::pi * half * std::cos(phi) * disk_rectangle_area(rho, x0, x1, y0, y1);
      }
  }
  return volume;
}

}  // namespace sandwall
