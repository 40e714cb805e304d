#include "sandwall/walls/saw_tooth.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "sandwall/core/error.hpp"

namespace sandwall {

double SawToothProfile::tooth_base() const { return height > 0.0 ? 2.0 * height / std::tan(inclination) : 0.0; }

double SawToothProfile::area_below(double x0, double x1) const {
  const double tooth = std::min(tooth_base(), spacing);
  if (height <= 0.0 || tooth <= 0.0) return 0.0;
  const double rise = 0.5 * (spacing - tooth);  // start of the tooth in its period
  const double half = 0.5 * tooth;
  // Area from the start of a period to local coordinate t ∈ [0, s_g].
  const auto within = [&](double t) {
    if (t <= rise) return 0.0;
    if (t <= rise + half) return 0.5 * height * (t - rise) * (t - rise) / half;
    if (t <= rise + tooth) {
      const double u = t - rise - half;
      return 0.5 * height * half + height * u - 0.5 * height * u * u / half;
    }
    return height * half;
  };
  const auto cumulative = [&](double x) {
    const double periods = std::floor((x - x_start) / spacing);
    return periods * height * half + within(x - x_start - periods * spacing);
  };
  return cumulative(x1) - cumulative(x0);
}

double SawToothProfile::clearance(double x, double y) const {
  const double tooth = std::min(tooth_base(), spacing);
  if (height <= 0.0 || tooth <= 0.0) return y;
  const double half = 0.5 * tooth;
  // The nearest flank lies in this period or a neighbour; the floor is y = 0 wherever
  // no tooth stands.
  const double period = std::floor((x - x_start) / spacing);
  double distance = 1e300;
  bool below = false;
  for (double k = period - 1.0; k <= period + 1.0; k += 1.0) {
    const double peak = x_start + (k + 0.5) * spacing;
    for (double side : {-1.0, 1.0}) {
      // The flank from (peak + side·half, 0) to (peak, h_g).
      const double ax = peak + side * half, ex = -side * half, ey = height;
      const double t = std::clamp(((x - ax) * ex + y * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      distance = std::min(distance, std::hypot(x - ax - t * ex, y - t * ey));
    }
    if (std::abs(x - peak) < half) below = below || y < height * (1.0 - std::abs(x - peak) / half);
  }
  const double to_tooth_x = std::abs(x - (x_start + (period + 0.5) * spacing));
  if (to_tooth_x >= half) distance = std::min(distance, std::abs(y));  // over the floor
  return (below || y < 0.0) ? -distance : distance;
}

SawToothProfile SawToothProfile::from_roughness(double normalized_roughness, double d50, double spacing_d50) {
  SawToothProfile p;
  p.height = normalized_roughness * d50;
  p.spacing = spacing_d50 * d50;
  p.inclination = std::atan(2.0 * p.height / p.spacing);
  return p;
}

SawToothProfile SawToothProfile::groove_type(int type, double d50) {
  constexpr double deg = std::numbers::pi / 180.0;
  SawToothProfile p;
  p.height = d50;
  switch (type) {
    case 1:
      p.inclination = 45.0 * deg, p.spacing = 2.0 * d50;
      break;
    case 2:
      p.inclination = 45.0 * deg, p.spacing = 4.0 * d50;
      break;
    case 3:
      p.inclination = 45.0 * deg, p.spacing = 8.0 * d50;
      break;
    case 4:
      p.inclination = 45.0 * deg, p.spacing = 16.0 * d50;
      break;
    // α_g = 27° with h_g = d50: a base of 3.93·d50, so a flat of 0.07·d50 in each 4·d50 period.
    case 5:
      p.inclination = 27.0 * deg, p.spacing = 4.0 * d50;
      break;
    default:
      throw InputError("groove type " + std::to_string(type) + " does not exist: the paper's types are 1–5");
  }
  return p;
}

TriMesh make_saw_tooth_mesh(const SawToothProfile& p, const std::string& source) {
  if (!(p.spacing > 0.0)) throw InputError(source + ": groove spacing must be positive");
  if (!(p.length > 0.0) || !(p.width > 0.0)) throw InputError(source + ": wall length and width must be positive");
  if (p.height < 0.0) throw InputError(source + ": groove height must not be negative");
  if (p.overhang < 0.0) throw InputError(source + ": overhang must not be negative");
  const double base = p.tooth_base();
  if (p.height > 0.0 && !(p.inclination > 0.0 && p.inclination < std::numbers::pi / 2))
    throw InputError(source + ": groove inclination must lie in (0°, 90°)");
  if (base > p.spacing * (1.0 + 1e-9))  // 1e-9: round-off of tan at the exact fit
    throw InputError(
        fmt::format("{}: a tooth of height {:.4g} m at {:.4g}° has a base of {:.4g} m, wider than the "
                    "groove spacing {:.4g} m",
                    source, p.height, p.inclination * 180.0 / std::numbers::pi, base, p.spacing));
  const double tooth = std::min(base, p.spacing);
  const double flat = p.spacing - tooth;

  // The profile polyline (x, y), without repeated points.
  std::vector<std::array<double, 2>> line;
  const auto add = [&](double x, double y) {
    if (line.empty() || std::abs(line.back()[0] - x) > 1e-12 * p.spacing) line.push_back({x, y});
  };
  const auto periods = static_cast<long>(std::ceil(p.length / p.spacing - 1e-9));
  for (long k = 0; k < periods; ++k) {
    const double x0 = p.x_start + static_cast<double>(k) * p.spacing;
    add(x0, 0.0);
    if (p.height > 0.0) {
      add(x0 + 0.5 * flat, 0.0);
      add(x0 + 0.5 * flat + 0.5 * tooth, p.height);
      add(x0 + 0.5 * flat + tooth, 0.0);
    }
  }
  add(p.x_start + static_cast<double>(periods) * p.spacing, 0.0);

  // Extrude along z; triangles ordered so that their normals point up (+y), to the sand.
  const double z0 = -p.overhang, z1 = p.width + p.overhang;
  std::vector<std::array<Vec3, 3>> tris;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 a{line[i][0], line[i][1], z0}, b{line[i + 1][0], line[i + 1][1], z0};
    const Vec3 c{line[i + 1][0], line[i + 1][1], z1}, d{line[i][0], line[i][1], z1};
    tris.push_back({a, c, b});
    tris.push_back({a, d, c});
  }
  return TriMesh::from_triangles(tris, source);
}

}  // namespace sandwall
