// Seeded random numbers whose values are fixed by the seed on every platform:
// std::mt19937_64 is specified exactly by the standard, but the distributions are
// not, so uniform variates are made here from the raw 64-bit output.
#pragma once

#include <cstdint>
#include <random>

namespace sandwall {

class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::mt19937_64 engine_;
};

}  // namespace sandwall
