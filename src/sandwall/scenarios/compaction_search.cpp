#include "sandwall/scenarios/compaction_search.hpp"

#include <fmt/core.h>

#include <cmath>
#include <numbers>

#include "sandwall/core/error.hpp"

namespace sandwall {

std::string unsettled_end(std::uint64_t steps, double void_ratio, double stress_error, double unbalanced) {
  return fmt::format(
      "ended unsettled after {} steps (specimen.compaction_steps): e={:.4f}  stress error={:.3f}  unbalanced={:.4f}; "
      "the settling at the test friction follows",
      steps, void_ratio, stress_error, unbalanced);
}

std::string compaction_log_line(const CompactionResult& r, const CompactionParams& p, std::uint64_t steps,
                                double seconds, double unbalanced) {
  std::string line = fmt::format(
      "compacted: μ_c = {:.3f}°, e = {:.4f} after {} compaction(s), {} steps, {:.1f} s; unbalanced force "
      "ratio {:.4f}",
      r.friction_deg, r.void_ratio, r.iterations, steps, seconds, unbalanced);
  if (p.compaction_steps)
    line += fmt::format(" (the settling at μ_c ends after {} steps: specimen.compaction_steps)", *p.compaction_steps);
  return line;
}

CompactionResult search_compaction_friction(
    const CompactionParams& p, const std::function<std::pair<double, std::uint64_t>(double)>& compact_fresh,
    const ProgressReport& progress) {
  CompactionResult result;
  auto trial = [&](double friction_deg) {
    const auto [e, steps] = compact_fresh(friction_deg);
    result.trials.push_back({friction_deg, e, steps});
    ++result.iterations;
    if (progress) progress("compaction", fmt::format("μ_c = {:.3f}° → e0 = {:.4f} ({} steps)", friction_deg, e, steps));
    return e;
  };
  auto accept = [&](double friction_deg, double e) {
    result.void_ratio = e;
    result.friction_deg = friction_deg;
    return result;
  };
  if (!p.target_void_ratio) {
    const double deg = p.friction * 180.0 / std::numbers::pi;
    return accept(deg, trial(deg));
  }
  const double target = *p.target_void_ratio, tol = p.void_ratio_tolerance;
  double lo = 0.0, hi = 89.0;
  const double e_lo = trial(lo);
  if (std::abs(e_lo - target) <= tol) return accept(lo, e_lo);
  if (target < e_lo)
    throw InputError(
        fmt::format("specimen.target_void_ratio = {:.4f} cannot be reached: the densest packing of these "
                    "grains in this container (μ_c = 0°) has e0 = {:.4f}",
                    target, e_lo));
  const double e_hi = trial(hi);
  if (std::abs(e_hi - target) <= tol) return accept(hi, e_hi);
  if (target > e_hi)
    throw InputError(
        fmt::format("specimen.target_void_ratio = {:.4f} cannot be reached: this material reached e0 from "
                    "{:.4f} (μ_c = 0°) to {:.4f} (μ_c = 89°)",
                    target, e_lo, e_hi));
  // Regula falsi with the Illinois correction on f(μ_c) = e0(μ_c) − target.
  double f_lo = e_lo - target, f_hi = e_hi - target;
  int side = 0;
  double best_error = 1e300;
  while (result.iterations < p.max_iterations) {
    double mid = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
    const double e = trial(mid);
    const double f = e - target;
    best_error = std::min(best_error, std::abs(f));
    if (std::abs(f) <= tol) return accept(mid, e);
    if ((f < 0.0) == (f_lo < 0.0)) {
      lo = mid;
      f_lo = f;
      if (side == -1) f_hi *= 0.5;
      side = -1;
    } else {
      hi = mid;
      f_hi = f;
      if (side == 1) f_lo *= 0.5;
      side = 1;
    }
  }
  std::string tried;
  for (const auto& t : result.trials) tried += fmt::format(" ({:.2f}°, {:.4f})", t.friction_deg, t.void_ratio);
  throw InputError(
      fmt::format("specimen.target_void_ratio = {:.4f} not reached within ±{} after {} compactions "
                  "(closest {:.4f} away); trials (μ_c, e0):{}; raise specimen.max_iterations or the tolerance",
                  target, tol, result.iterations, best_error, tried));
}

}  // namespace sandwall
