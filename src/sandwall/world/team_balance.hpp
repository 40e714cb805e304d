// How a step's work is split among a thread team, phase by phase, from the times the
// threads measured.
//
// A step has two phases with a barrier between them: the contact passes (pairs and
// wall candidates), then the gather and integration of the spheres. Each thread owns
// a contiguous Morton range in each phase (world.cpp). One split for both phases,
// balanced on pair and sphere counts, left the two threads of the 5,000-sphere
// benchmark 12–16 % of every step waiting, though their total work agreed within 2 %:
// the lower range's pairs read spheres the other core has just moved, the upper
// range's gather reads force rows the other core has just written, so each range
// costs more in one phase and less in the other, and each thread waits once.
//
// So each phase has its own split, a fraction of the phase's work per thread, and
// every kInterval steps the fractions move towards each thread's measured speed in
// that phase. Where a split falls changes no bit: every range writes only its own
// rows. Times come from the clock, so the split differs from run to run; results do
// not.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandwall {

class TeamBalance {
 public:
  enum Phase : std::size_t { kContacts = 0, kSpheres = 1 };
  static constexpr std::size_t kPhases = 2;
  // Steps between re-weightings: enough to average out the clock's and the
  // machine's noise, few enough to follow a specimen that changes (compaction).
  static constexpr std::uint64_t kInterval = 32;

  // Before a team of `threads` starts: a team of another size starts over from
  // equal fractions.
  void prepare(int threads);

  // The fraction of `phase`'s work before thread t's share in a team of `threads`:
  // 0 for the first thread, 1 past the last. A team that is not the prepared size
  // gets equal fractions.
  double start_fraction(Phase phase, int t, int threads) const;

  // Inside the team: thread t spent `seconds` on its share of `phase`.
  void record(Phase phase, int t, double seconds) { busy_[static_cast<std::size_t>(t)].seconds[phase] += seconds; }

  // After the team, once per step: every kInterval steps re-weights the fractions.
  void end_step();

  // The current fractions of `phase`, one per thread (sums to 1).
  const std::vector<double>& weights(Phase phase) const { return weights_[phase]; }

 private:
  // One cache line per thread: the threads write their times at the same moment.
  struct alignas(64) Busy {
    std::array<double, kPhases> seconds{};
  };
  std::array<std::vector<double>, kPhases> weights_;
  std::array<std::vector<double>, kPhases> cumulative_;  // start fraction per thread
  std::vector<Busy> busy_;
  std::vector<double> speed_;  // end_step's scratch, sized once: no allocation in a step
  std::uint64_t steps_ = 0;

  void update_cumulative();
};

}  // namespace sandwall
