#include "sandwall/particles/random_placement.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sandwall/core/error.hpp"

namespace sandwall {
namespace {

// A cell grid over the box, cells no smaller than the largest diameter, so that a
// sphere can only touch spheres of its own and the adjacent cells.
class PlacementGrid {
 public:
  PlacementGrid(const PlacementBox& box, double cell_size) : box_(box) {
    for (int k = 0; k < 3; ++k) {
      const double length = box.upper[k] - box.lower[k];
      cells_[k] = std::max(1, static_cast<int>(std::floor(length / cell_size)));
      size_[k] = length > 0.0 ? length / cells_[k] : 1.0;  // a flat axis: one cell
    }
    members_.resize(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2]);
  }

  // Whether a sphere (x, r) overlaps none of the spheres added so far.
  bool free(const Vec3& x, double r, const std::vector<Vec3>& centre, const std::vector<double>& radius) const {
    std::array<int, 3> c{}, from{}, to{};
    for (int k = 0; k < 3; ++k) {
      c[k] = cell_of(x[k], k);
      // Along a periodic axis of fewer than three cells every cell is a neighbour.
      from[k] = box_.periodic[k] && cells_[k] < 3 ? 0 : c[k] - 1;
      to[k] = box_.periodic[k] && cells_[k] < 3 ? cells_[k] - 1 : c[k] + 1;
    }
    for (int i = from[0]; i <= to[0]; ++i)
      for (int j = from[1]; j <= to[1]; ++j)
        for (int l = from[2]; l <= to[2]; ++l) {
          const std::array<int, 3> n{i, j, l};
          std::array<int, 3> w{};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            w[k] = n[k];
            if (box_.periodic[k]) w[k] = (n[k] % cells_[k] + cells_[k]) % cells_[k];
            inside = inside && w[k] >= 0 && w[k] < cells_[k];
          }
          if (!inside) continue;
          for (std::uint32_t s : members_[index(w)]) {
            Vec3 d = centre[s] - x;
            for (int k = 0; k < 3; ++k)
              if (box_.periodic[k]) {
                const double period = box_.upper[k] - box_.lower[k];
                d[k] -= period * std::round(d[k] / period);
              }
            const double reach = r + radius[s];
            if (norm2(d) < reach * reach) return false;
          }
        }
    return true;
  }

  void add(const Vec3& x, std::uint32_t s) {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = cell_of(x[k], k);
    members_[index(c)].push_back(s);
  }

 private:
  const PlacementBox& box_;
  std::array<int, 3> cells_{};
  Vec3 size_;
  std::vector<std::vector<std::uint32_t>> members_;

  int cell_of(double x, int k) const {
    return std::clamp(static_cast<int>(std::floor((x - box_.lower[k]) / size_[k])), 0, cells_[k] - 1);
  }
  std::size_t index(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[2]) * cells_[1] + c[1]) * cells_[0] + c[0];
  }
};

}  // namespace

std::vector<Vec3> place_randomly(const std::vector<double>& radius, const PlacementBox& box, Random& random,
                                 const std::string& what, std::size_t max_tries) {
  std::vector<Vec3> centre(radius.size());
  if (radius.empty()) return centre;
  std::vector<std::uint32_t> order(radius.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return radius[a] > radius[b]; });
  const double r_max = radius[order.front()];
  PlacementGrid grid(box, 2.0 * r_max);
  std::size_t placed = 0;
  for (std::uint32_t s : order) {
    const double r = radius[s];
    Vec3 lo = box.lower, hi = box.upper;
    for (int k = 0; k < 3; ++k)
      if (!box.periodic[k] && box.upper[k] > box.lower[k]) {
        lo[k] += r;
        hi[k] -= r;
      }
    if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z))
      throw InputError(fmt::format("{}: the box is too small for a sphere of radius {:.4g} m", what, r));
    bool done = false;
    for (std::size_t t = 0; t < max_tries && !done; ++t) {
      const Vec3 x{random.uniform(lo.x, hi.x), random.uniform(lo.y, hi.y), random.uniform(lo.z, hi.z)};
      if (box.clearance && box.clearance(x) < r) continue;
      if (!grid.free(x, r, centre, radius)) continue;
      centre[s] = x;
      grid.add(x, s);
      done = true;
    }
    if (!done)
      throw InputError(
          fmt::format("{}: no room for sphere {} of {} (radius {:.4g} m) after {} random tries; the "
                      "box is too small for the grains at the placement density",
                      what, placed + 1, radius.size(), r, max_tries));
    ++placed;
  }
  return centre;
}

}  // namespace sandwall
