#include "sandwall/particles/grain_size_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sandwall/core/error.hpp"

namespace sandwall {

GrainSizeDistribution GrainSizeDistribution::linear(double d_min, double d_max) {
  if (!(d_min > 0.0)) throw InputError("grain size distribution: d_min must be positive");
  if (!(d_max >= d_min)) throw InputError("grain size distribution: d_min must not exceed d_max");
  GrainSizeDistribution g;
  g.diameters_ = {d_min, d_max};
  g.passing_ = {0.0, 1.0};
  return g;
}

GrainSizeDistribution GrainSizeDistribution::table(std::vector<double> diameters, std::vector<double> passing) {
  if (diameters.size() < 2 || diameters.size() != passing.size())
    throw InputError("grain size table: needs at least two diameters and as many passing fractions");
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    if (!(diameters[i] > 0.0)) throw InputError("grain size table: diameters must be positive");
    if (i > 0 && !(diameters[i] > diameters[i - 1])) throw InputError("grain size table: diameters must increase");
    if (i > 0 && passing[i] < passing[i - 1]) throw InputError("grain size table: passing fractions must not decrease");
  }
  if (std::abs(passing.back() - 1.0) > 1e-9) throw InputError("grain size table: the last passing fraction must be 1");
  GrainSizeDistribution g;
  g.linear_ = false;
  g.diameters_ = std::move(diameters);
  g.passing_ = std::move(passing);
  // Within a bin the mass is spread uniformly in diameter; the number of grains per
  // unit mass there is ∝ 1/d³, so the bin's number weight is Δm·⟨1/d³⟩ over the bin.
  double total = 0.0;
  g.number_cdf_.assign(g.diameters_.size(), 0.0);
  for (std::size_t i = 1; i < g.diameters_.size(); ++i) {
    const double a = g.diameters_[i - 1], b = g.diameters_[i];
    const double mean_inverse_cube = (1.0 / (a * a) - 1.0 / (b * b)) / (2.0 * (b - a));
    total += (g.passing_[i] - g.passing_[i - 1]) * mean_inverse_cube;
    g.number_cdf_[i] = total;
  }
  for (double& c : g.number_cdf_) c /= total;
  return g;
}

double GrainSizeDistribution::sample_diameter(Random& random) const {
  if (linear_) return random.uniform(diameters_.front(), diameters_.back());
  const double u = random.uniform();
  const auto it = std::upper_bound(number_cdf_.begin(), number_cdf_.end(), u);
  const std::size_t bin =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - number_cdf_.begin()), 1, diameters_.size() - 1);
  // Within the bin, by number ∝ 1/d³·(uniform mass in d): inverse of the CDF of 1/d².
  const double a = diameters_[bin - 1], b = diameters_[bin];
  const double v = random.uniform();
  return 1.0 / std::sqrt(1.0 / (a * a) - v * (1.0 / (a * a) - 1.0 / (b * b)));
}

double GrainSizeDistribution::nominal_d50() const {
  if (linear_) return 0.5 * (diameters_.front() + diameters_.back());
  for (std::size_t i = 1; i < diameters_.size(); ++i)
    if (passing_[i] >= 0.5) {
      const double f = (0.5 - passing_[i - 1]) / std::max(passing_[i] - passing_[i - 1], 1e-300);
      return diameters_[i - 1] + f * (diameters_[i] - diameters_[i - 1]);
    }
  return diameters_.back();
}

double GrainSizeDistribution::d_max() const { return diameters_.back(); }
double GrainSizeDistribution::d_min() const {
  if (linear_) return diameters_.front();
  for (std::size_t i = 1; i < diameters_.size(); ++i)
    if (passing_[i] > 0.0) return diameters_[i - 1];
  return diameters_.front();
}

std::string GrainSizeDistribution::describe() const {
  if (linear_) return "linear (uniform by number)";
  return "sieve table of " + std::to_string(diameters_.size()) + " points";
}

GrainSizeSummary summarize(const std::vector<double>& diameters) {
  GrainSizeSummary s;
  s.count = diameters.size();
  if (diameters.empty()) return s;
  std::vector<double> d = diameters;
  std::sort(d.begin(), d.end());
  s.d_min = d.front();
  s.d_max = d.back();
  s.d50_number = d[d.size() / 2];
  double total = 0.0;
  for (double x : d) total += x * x * x;
  const auto by_mass = [&](double fraction) {
    double acc = 0.0;
    for (double x : d) {
      acc += x * x * x;
      if (acc >= fraction * total) return x;
    }
    return d.back();
  };
  s.d10 = by_mass(0.1);
  s.d50 = by_mass(0.5);
  s.d60 = by_mass(0.6);
  s.uniformity = s.d60 / s.d10;
  s.solid_volume = std::numbers::pi / 6.0 * total;
  return s;
}

}  // namespace sandwall
