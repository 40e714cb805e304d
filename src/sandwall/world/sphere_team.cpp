// World::advance_spheres: stages 2, 3 and 5 of a step (contact forces, their sums,
// the motion of the spheres) in one thread team, one of two ways.
//
// Each thread owns contiguous ranges in Morton order, so that most of what its pair
// pass reads and writes is what its own sums and integration touch next and the data
// stays in that core's cache from step to step (handing out chunks dynamically cost
// 44 % of the 2-thread throughput: the rows moved between the cores every step).
//
// Gathered (tables in the caches): the pair pass writes each contact's force row;
// after the team's barrier each sphere sums the rows of its pairs. The two phases
// are split by their own fractions (TeamBalance).
//
// Summed (tables beyond the caches, where the gather's scattered reads wait on
// memory): the pair pass adds each contact to its two spheres as it computes it, in
// row order, which is each sphere's summing order (contact_forces.cpp). Thread t owns
// a range of spheres and the pairs whose first sphere is in it; a sphere whose pairs
// are all its own thread's is complete when that range is done, and after the barrier
// its thread adds its walls and moves it. A sphere that a pair of an earlier range
// touches — it is "gathered" — would get terms from two threads in an order that
// depends on their timing: it sums its rows after the barrier, the team sharing those
// spheres. Where a split would gather more than a tenth of the spheres the step
// gathers instead (force_summing.hpp).
//
// Either way every sum is taken in the same order whatever the team's size and
// wherever a split falls, and so is every bit.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <variant>

#include "sandwall/core/parallel.hpp"
#include "sandwall/dynamics/integrator.hpp"
#include "sandwall/world/world.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sandwall {
namespace {

// The first sphere at which `fraction` of the cost is reached: pairs plus two a
// sphere (the sum and the integration of a sphere cost about two pairs).
std::size_t share_boundary(double fraction, const PairTable& pairs, std::size_t n) {
  if (fraction <= 0.0) return 0;
  if (fraction >= 1.0) return n;
  const auto cost = [&](std::size_t s) { return static_cast<double>(pairs.first_start[s]) + 2.0 * s; };
  const double target = cost(n) * fraction;
  std::size_t lo = 0, hi = n;
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (cost(mid) < target)
      lo = mid + 1;
    else
      hi = mid;
  }
  // Multiples of 64 spheres and pairs: of any SIMD lane count, so that only the
  // team's last range has a remainder done one by one.
  return lo / 64 * 64;
}

// What thread t owns in the gathered step: in the contact phase a range of pairs
// and the wall candidates of a range of spheres, in the sphere phase a range of
// spheres.
struct ThreadShare {
  std::size_t sphere_begin, sphere_end, pair_begin, pair_end, candidate_begin, candidate_end;
};

ThreadShare thread_share(int t, int threads, const TeamBalance& balance, const PairTable& pairs,
                         const WallContactTable& walls, std::size_t n) {
  const auto boundary = [&](TeamBalance::Phase phase, int u) {
    return share_boundary(balance.start_fraction(phase, u, threads), pairs, n);
  };
  const std::size_t c0 = boundary(TeamBalance::kContacts, t), c1 = boundary(TeamBalance::kContacts, t + 1);
  const auto pair_at = [&](std::size_t s) {
    return s == n ? pairs.size() : std::size_t{pairs.first_start[s]} / 64 * 64;
  };
  return {boundary(TeamBalance::kSpheres, t),
          boundary(TeamBalance::kSpheres, t + 1),
          pair_at(c0),
          pair_at(c1),
          walls.sphere_start[c0],
          walls.sphere_start[c1]};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void World::advance_spheres() {
  int team = 1;
#ifdef _OPENMP
  if (particles.size() + pairs.size() >= kParallelMinItems) team = omp_get_max_threads();
#endif
  balance_.prepare(team);
  summing_ = choose_summing(team);
  if (summing_)
    advance_summed(team);
  else
    advance_gathered(team);
  balance_.end_step();
}

bool World::choose_summing(int team) {
  switch (settings.force_summing) {
    case ForceSumming::gathered:
      return false;
    case ForceSumming::in_pair_pass:
      split_team(team);
      return true;
    case ForceSumming::automatic:
      break;
  }
  if (pairs.size() <= kSummedPairRows) return false;
  split_team(team);
  return static_cast<double>(gathered_spheres_.size()) <= kMaxGatheredFraction * static_cast<double>(particles.size());
}

void World::advance_gathered(int team) {
  const std::size_t n = particles.size();
  std::size_t overflow = kNoOverflow;
  double max_drift2 = 0.0;
  std::size_t first_invalid = static_cast<std::size_t>(-1);
  std::size_t first_too_fast = static_cast<std::size_t>(-1);
  // One barrier per step: every contact is written before any sphere sums its forces.
#pragma omp parallel if (team > 1) num_threads(team) reduction(min                                        \
                                                               : overflow, first_invalid, first_too_fast) \
    reduction(max                                                                                         \
              : max_drift2)
  {
    int t = 0, threads = 1;
#ifdef _OPENMP
    t = omp_get_thread_num();
    threads = omp_get_num_threads();
#endif
    const ThreadShare share = thread_share(t, threads, balance_, pairs, wall_contacts, n);
    auto start = std::chrono::steady_clock::now();
    compute_pair_forces(share.pair_begin, share.pair_end, false);
    overflow = compute_wall_forces(share.candidate_begin, share.candidate_end);
    balance_.record(TeamBalance::kContacts, t, seconds_since(start));
#pragma omp barrier
    // A mesh wall with too many features under one sphere stops the step before any
    // sphere moves; each thread sees only its own part of `overflow`, so the test is
    // repeated on the reduction after the team.
    if (overflow == kNoOverflow) {
      IntegrationResult c;
      start = std::chrono::steady_clock::now();
      // The walls' sums read only the contact rows and write only the walls, which
      // no sphere reads in this phase; the first thread adds them in its fixed order
      // while the others start on their spheres (its share shrinks by what they cost).
      if (t == 0) gather_wall_forces();
      gather_sphere_forces(share.sphere_begin, share.sphere_end);
      integrate_spheres(particles, share.sphere_begin, share.sphere_end, dt_, settings.local_damping, settings.planar,
                        position_at_rebuild_, settings.simd_lanes, c);
      max_drift2 = c.max_drift2;
      first_invalid = c.first_invalid;
      first_too_fast = c.first_too_fast;
      balance_.record(TeamBalance::kSpheres, t, seconds_since(start));
    }
  }
  finish_team(overflow, {max_drift2, first_invalid, first_too_fast});
}

void World::split_team(int team) {
  const std::size_t n = particles.size();
  const auto size = static_cast<std::size_t>(team);
  team_split_.resize(size + 1);
  for (std::size_t t = 0; t <= size; ++t)
    team_split_[t] =
        share_boundary(balance_.start_fraction(TeamBalance::kContacts, static_cast<int>(t), team), pairs, n);
  if (team == 1) {
    gathered_.clear();
    gathered_spheres_.clear();
    gathered_split_.clear();
    return;
  }
  if (team_split_ == gathered_split_ && pairs.index_generation == gathered_generation_ && gathered_.size() == n) return;
  gathered_split_ = team_split_;
  gathered_generation_ = pairs.index_generation;
  gathered_.assign(n, 0);
  gathered_spheres_.clear();
  for (std::size_t t = 1; t < size; ++t) {
    // The rows before `own` are the earlier ranges'; a sphere's rows as second are
    // listed ascending, so its first one says whether any of them is.
    const std::uint32_t own = pairs.first_start[team_split_[t]];
    for (std::size_t i = team_split_[t]; i < team_split_[t + 1]; ++i) {
      const std::uint32_t k = pairs.second_start[i];
      if (k == pairs.second_start[i + 1] || pairs.second_pairs[k] >= own) continue;
      gathered_[i] = 1;
      gathered_spheres_.push_back(static_cast<std::uint32_t>(i));
    }
  }
}

void World::finish_summed_spheres(std::size_t begin, std::size_t end, IntegrationResult& checks) {
  const auto finish = [&](std::size_t from, std::size_t to) {
    if (from == to) return;
    add_wall_forces(from, to);
    integrate_spheres(particles, from, to, dt_, settings.local_damping, settings.planar, position_at_rebuild_,
                      settings.simd_lanes, checks);
  };
  std::size_t run = begin;
  if (!gathered_.empty())
    for (std::size_t i = begin; i < end; ++i)
      if (gathered_[i] != 0) {
        finish(run, i);
        run = i + 1;
      }
  finish(run, end);
}

void World::advance_summed(int team) {
  std::size_t overflow = kNoOverflow;
  double max_drift2 = 0.0;
  std::size_t first_invalid = static_cast<std::size_t>(-1);
  std::size_t first_too_fast = static_cast<std::size_t>(-1);
  // One barrier per step, before any sphere moves: a mesh wall with too many
  // features under one sphere stops the step there, and the gathered spheres' rows
  // are all written.
  std::atomic<bool> overflowed{false};
#pragma omp parallel if (team > 1) num_threads(team) reduction(min                                        \
                                                               : overflow, first_invalid, first_too_fast) \
    reduction(max                                                                                         \
              : max_drift2)
  {
    int t = 0;
#ifdef _OPENMP
    t = omp_get_thread_num();
#endif
    const auto u = static_cast<std::size_t>(t);
    const std::size_t begin = team_split_[u], end = team_split_[u + 1];
    auto start = std::chrono::steady_clock::now();
    start_force_sums(begin, end);
    overflow = compute_wall_forces(wall_contacts.sphere_start[begin], wall_contacts.sphere_start[end]);
    if (overflow != kNoOverflow) overflowed.store(true, std::memory_order_relaxed);
    compute_pair_forces(pairs.first_start[begin], pairs.first_start[end], true);
    balance_.record(TeamBalance::kContacts, t, seconds_since(start));
#pragma omp barrier
    IntegrationResult c;
    if (!overflowed.load(std::memory_order_relaxed)) {
      start = std::chrono::steady_clock::now();
      // The walls' sums read only the contact rows and write only the walls; the
      // first thread adds them in its fixed order while the others start on their
      // spheres. Then the gathered spheres, shared by count, in runs of consecutive ones.
      if (t == 0) gather_wall_forces();
      finish_summed_spheres(begin, end, c);
      const std::size_t m = gathered_spheres_.size(), threads = team_split_.size() - 1;
      std::size_t k = m * u / threads;
      const std::size_t k_end = m * (u + 1) / threads;
      while (k < k_end) {
        const std::size_t from = gathered_spheres_[k];
        std::size_t to = from + 1;
        for (++k; k < k_end && gathered_spheres_[k] == to; ++k) ++to;
        gather_sphere_forces(from, to);
        integrate_spheres(particles, from, to, dt_, settings.local_damping, settings.planar, position_at_rebuild_,
                          settings.simd_lanes, c);
      }
      balance_.record(TeamBalance::kSpheres, t, seconds_since(start));
    }
    max_drift2 = c.max_drift2;
    first_invalid = c.first_invalid;
    first_too_fast = c.first_too_fast;
  }
  finish_team(overflow, {max_drift2, first_invalid, first_too_fast});
}

void World::finish_team(std::size_t overflow, const IntegrationResult& checks) {
  if (overflow != kNoOverflow) throw_wall_overflow(overflow);
  if (checks.first_invalid != static_cast<std::size_t>(-1) || checks.first_too_fast != static_cast<std::size_t>(-1))
    throw_integration_failure(checks);
  max_sphere_drift2_ = checks.max_drift2;
}

}  // namespace sandwall
