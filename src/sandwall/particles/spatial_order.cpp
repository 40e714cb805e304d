#include "sandwall/particles/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace sandwall {
namespace {

// Spreads the low 21 bits of v so that two zero bits separate each of them.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

constexpr int kBits = 21;  // a code's bits along each axis: 3 × 21 of its 64

// The bits an axis of length `extent` takes when the longest is `longest`: kBits less
// m, the power of two by which it is shorter, rounded (the smallest m with
// extent·2^m·√2 ≥ longest; multiplications and no logarithm, so that every library
// gives the same m).
int axis_bits(double extent, double longest) {
  int m = 0;
  while (m < kBits && std::ldexp(extent * std::numbers::sqrt2, m) < longest) ++m;
  return kBits - m;
}

}  // namespace

std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& positions, const Vec3& lower, const Vec3& upper,
                                        MortonCells cells) {
  const std::size_t n = positions.size();
  const Vec3 extent = upper - lower;
  const double longest = std::max({extent[0], extent[1], extent[2]});
  double top[3];  // the largest cell index along each axis
  for (int k = 0; k < 3; ++k) {
    const int bits = cells == MortonCells::near_cubes ? axis_bits(extent[k], longest) : kBits;
    top[k] = static_cast<double>((std::uint64_t{1} << bits) - 1);
  }
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double u = extent[k] > 0.0 ? (positions[i][k] - lower[k]) / extent[k] : 0.0;
      c[k] = static_cast<std::uint64_t>(std::clamp(u, 0.0, 1.0) * top[k]);
    }
    code[i] = spread_bits(c[0]) | spread_bits(c[1]) << 1 | spread_bits(c[2]) << 2;
  }
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
  return order;
}

double mean_index_distance(const std::vector<std::uint32_t>& first, const std::vector<std::uint32_t>& second,
                           std::size_t n) {
  if (first.empty() || n == 0) return 0.0;
  double sum = 0.0;
  for (std::size_t p = 0; p < first.size(); ++p)
    sum += static_cast<double>(first[p] > second[p] ? first[p] - second[p] : second[p] - first[p]);
  return sum / static_cast<double>(first.size()) / static_cast<double>(n);
}

}  // namespace sandwall
