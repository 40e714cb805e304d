#include "sandwall/distributed/slab_decomposition.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "sandwall/core/error.hpp"

namespace sandwall {

SlabDecomposition SlabDecomposition::balanced(const std::vector<Vec3>& centres, int parts) {
  if (parts < 1) throw InputError("a decomposition needs at least one part");
  std::vector<double> x(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) x[i] = centres[i].x;
  std::sort(x.begin(), x.end());
  SlabDecomposition d;
  d.cuts_.push_back(-std::numeric_limits<double>::infinity());
  const std::size_t n = x.size();
  for (int r = 1; r < parts; ++r) {
    const std::size_t k = n * static_cast<std::size_t>(r) / static_cast<std::size_t>(parts);
    if (k == 0 || k >= n) throw InputError("more ranks than spheres: every rank needs spheres of its own");
    d.cuts_.push_back(0.5 * (x[k - 1] + x[k]));
  }
  d.cuts_.push_back(std::numeric_limits<double>::infinity());
  return d;
}

SlabDecomposition SlabDecomposition::weighted(const std::vector<Vec3>& centres, const std::vector<double>& weight,
                                              int parts) {
  if (parts < 1) throw InputError("a decomposition needs at least one part");
  const std::size_t n = centres.size();
  if (static_cast<std::size_t>(parts) > n)
    throw InputError("more ranks than spheres: every rank needs spheres of its own");
  std::vector<std::uint32_t> order(n);
  for (std::uint32_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return centres[a].x < centres[b].x; });
  double total = 0.0;
  for (double w : weight) total += w;
  SlabDecomposition d;
  d.cuts_.push_back(-std::numeric_limits<double>::infinity());
  double before = 0.0;  // the weight of order[0 .. k)
  std::size_t k = 0;
  for (int r = 1; r < parts; ++r) {
    const double target = total * r / parts;
    while (k < n && before + weight[order[k]] <= target) before += weight[order[k++]];
    // At least one sphere in every slab, below and above.
    const std::size_t lowest = static_cast<std::size_t>(r), highest = n - static_cast<std::size_t>(parts - r);
    const std::size_t at = std::clamp(k, lowest, highest);
    d.cuts_.push_back(0.5 * (centres[order[at - 1]].x + centres[order[at]].x));
  }
  d.cuts_.push_back(std::numeric_limits<double>::infinity());
  return d;
}

int SlabDecomposition::owner(double x) const {
  // The last cut not above x: cut[r] <= x < cut[r+1].
  const auto it = std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, x);
  return static_cast<int>(it - (cuts_.begin() + 1));
}

void SlabDecomposition::holders(double x, double halo, std::vector<int>& out) const {
  out.clear();
  for (int r = 0; r < parts(); ++r)
    if (x >= cuts_[r] - halo && x < cuts_[r + 1] + halo) out.push_back(r);
}

}  // namespace sandwall
