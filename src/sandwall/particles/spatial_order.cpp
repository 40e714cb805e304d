#include "sandwall/particles/spatial_order.hpp"

#include <algorithm>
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

}  // namespace

std::vector<std::uint32_t> morton_order(const std::vector<Vec3>& positions, const Vec3& lower, const Vec3& upper) {
  const std::size_t n = positions.size();
  std::vector<std::uint64_t> code(n);
  const double cells = static_cast<double>((1u << 21) - 1);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double extent = upper[k] - lower[k];
      const double u = extent > 0.0 ? (positions[i][k] - lower[k]) / extent : 0.0;
      c[k] = static_cast<std::uint64_t>(std::clamp(u, 0.0, 1.0) * cells);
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
