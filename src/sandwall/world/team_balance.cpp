#include "sandwall/world/team_balance.hpp"

#include <algorithm>

namespace sandwall {

void TeamBalance::prepare(int threads) {
  const auto size = static_cast<std::size_t>(std::max(threads, 1));
  if (busy_.size() == size) return;
  busy_.assign(size, Busy{});
  speed_.assign(size, 0.0);
  for (auto& w : weights_) w.assign(size, 1.0 / static_cast<double>(size));
  steps_ = 0;
  update_cumulative();
}

double TeamBalance::start_fraction(Phase phase, int t, int threads) const {
  if (t <= 0) return 0.0;
  if (t >= threads) return 1.0;
  if (static_cast<std::size_t>(threads) != busy_.size()) return static_cast<double>(t) / threads;
  return cumulative_[phase][static_cast<std::size_t>(t)];
}

void TeamBalance::end_step() {
  const std::size_t threads = busy_.size();
  if (threads < 2 || ++steps_ % kInterval != 0) return;
  for (std::size_t phase = 0; phase < kPhases; ++phase) {
    // A thread's speed in the phase is its fraction of the work per second; the
    // balanced split gives each thread a fraction proportional to its speed. Half
    // the step towards it, so that one noisy interval does not swing the split.
    std::vector<double>& speed = speed_;
    double total = 0.0;
    bool measured = true;
    for (std::size_t t = 0; t < threads; ++t) {
      const double seconds = busy_[t].seconds[phase];
      measured = measured && seconds > 0.0;
      speed[t] = measured ? weights_[phase][t] / seconds : 0.0;
      total += speed[t];
    }
    if (!measured) continue;
    // No share below a tenth of an equal one: a thread the system stopped for a
    // while must still get work back once it runs.
    const double floor = 0.1 / static_cast<double>(threads);
    double sum = 0.0;
    for (std::size_t t = 0; t < threads; ++t) {
      double& w = weights_[phase][t];
      w = std::max(0.5 * (w + speed[t] / total), floor);
      sum += w;
    }
    for (double& w : weights_[phase]) w /= sum;
  }
  for (Busy& b : busy_) b = Busy{};
  update_cumulative();
}

void TeamBalance::update_cumulative() {
  for (std::size_t phase = 0; phase < kPhases; ++phase) {
    cumulative_[phase].assign(busy_.size(), 0.0);
    for (std::size_t t = 1; t < busy_.size(); ++t)
      cumulative_[phase][t] = cumulative_[phase][t - 1] + weights_[phase][t - 1];
  }
}

}  // namespace sandwall
