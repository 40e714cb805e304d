#include "sandwall/analysis/oedometer_response.hpp"

#include <cmath>
#include <functional>

namespace sandwall {
namespace {

// Least-squares slope of y(p) against x(p) over the points `in` takes; 0 with fewer than two.
double slope(const std::vector<OedometerPoint>& s, const std::function<bool(const OedometerPoint&)>& in,
             double (*x)(const OedometerPoint&), double (*y)(const OedometerPoint&), int* count = nullptr) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const OedometerPoint& p : s) {
    if (!in(p)) continue;
    n += 1.0;
    sx += x(p);
    sy += y(p);
    sxx += x(p) * x(p);
    sxy += x(p) * y(p);
  }
  if (count) *count = static_cast<int>(n);
  const double d = n * sxx - sx * sx;
  return n >= 2.0 && d != 0.0 ? (n * sxy - sx * sy) / d : 0.0;
}

double strain(const OedometerPoint& p) { return p.strain; }
double stress(const OedometerPoint& p) { return p.sigma_v; }
double log_stress(const OedometerPoint& p) { return std::log10(p.sigma_v); }
double void_ratio(const OedometerPoint& p) { return p.void_ratio; }

}  // namespace

OedometerResponse analyse_oedometer(const std::vector<OedometerPoint>& s) {
  OedometerResponse r;
  for (const OedometerPoint& p : s)
    if (p.sigma_v > r.max_stress) {
      r.max_stress = p.sigma_v;
      r.strain_at_max = p.strain;
      r.void_ratio_at_max = p.void_ratio;
    }
  const double half = 0.5 * r.max_stress;
  const auto loading = [half](const OedometerPoint& p) { return !p.unloading && p.sigma_v >= half; };
  const auto unloading = [half](const OedometerPoint& p) { return p.unloading && p.sigma_v >= half; };
  const auto unloaded = [](const OedometerPoint& p) { return p.unloading && p.sigma_v > 0.0; };
  r.modulus_loading = slope(s, loading, strain, stress, &r.loading_points);
  r.modulus_unloading = slope(s, unloading, strain, stress, &r.unloading_points);
  r.compression_index = -slope(s, loading, log_stress, void_ratio);
  r.swelling_index = -slope(s, unloaded, log_stress, void_ratio);
  double k0_sum = 0.0;
  int k0_count = 0;
  for (const OedometerPoint& p : s)
    if (loading(p)) {
      k0_sum += p.sigma_h / p.sigma_v;
      ++k0_count;
    }
  r.k0_loading = k0_count > 0 ? k0_sum / k0_count : 0.0;
  if (!s.empty() && s.back().sigma_v > 0.0) r.k0_unloaded = s.back().sigma_h / s.back().sigma_v;
  return r;
}

}  // namespace sandwall
