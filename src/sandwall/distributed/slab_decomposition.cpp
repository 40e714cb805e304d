#include "sandwall/distributed/slab_decomposition.hpp"

#include <algorithm>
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
