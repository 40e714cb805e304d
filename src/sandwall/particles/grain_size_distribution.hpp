// Grain size distributions (docs/engine.md "Specimen preparation"): the paper's "linear" one — diameter
// uniformly distributed by number between d_min and d_max — and a tabulated sieve
// curve (diameter → mass fraction passing). Sampling is seeded and reproducible.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sandwall/core/random.hpp"

namespace sandwall {

struct GrainSizeSummary {
  std::size_t count = 0;
  double d_min = 0.0, d_max = 0.0;         // m, of the sample
  double d50_number = 0.0;                 // m, median by number
  double d10 = 0.0, d50 = 0.0, d60 = 0.0;  // m, by mass (sieve convention)
  double uniformity = 0.0;                 // -, U_c = d60/d10
  double solid_volume = 0.0;               // m³
};

class GrainSizeDistribution {
 public:
  static GrainSizeDistribution linear(double d_min, double d_max);
  // diameters (m, increasing) and mass fractions passing (0…1, non-decreasing, last 1).
  static GrainSizeDistribution table(std::vector<double> diameters, std::vector<double> passing);

  double sample_diameter(Random& random) const;
  // The d50 the scenarios scale sizes by: for "linear" the paper's (d_min+d_max)/2
  // (the number median); for a table the mass d50 interpolated from the curve.
  double nominal_d50() const;
  double d_max() const;
  double d_min() const;
  std::string describe() const;

 private:
  bool linear_ = true;
  std::vector<double> diameters_;
  std::vector<double> passing_;
  std::vector<double> number_cdf_;  // table: cumulative number fraction per bin
};

// Statistics of a sample of diameters (m).
GrainSizeSummary summarize(const std::vector<double>& diameters);

}  // namespace sandwall
