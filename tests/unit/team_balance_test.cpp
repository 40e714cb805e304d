#include "sandwall/world/team_balance.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace sandwall {
namespace {

// Feeds the balance the times of threads that do a phase's work at fixed speeds
// (fractions of the work per second) for `intervals` re-weightings.
void run_team(TeamBalance& balance, const std::vector<double>& contact_speed, const std::vector<double>& sphere_speed,
              int intervals) {
  const int threads = static_cast<int>(contact_speed.size());
  for (int k = 0; k < intervals * static_cast<int>(TeamBalance::kInterval); ++k) {
    for (int t = 0; t < threads; ++t) {
      const auto u = static_cast<std::size_t>(t);
      balance.record(TeamBalance::kContacts, t, balance.weights(TeamBalance::kContacts)[u] / contact_speed[u]);
      balance.record(TeamBalance::kSpheres, t, balance.weights(TeamBalance::kSpheres)[u] / sphere_speed[u]);
    }
    balance.end_step();
  }
}

TEST(TeamBalance, StartsEqualAndSpansTheWork) {
  TeamBalance balance;
  balance.prepare(4);
  for (int t = 0; t <= 4; ++t)
    EXPECT_DOUBLE_EQ(balance.start_fraction(TeamBalance::kSpheres, t, 4), 0.25 * t) << "thread " << t;
  // A team of another size than the prepared one gets equal fractions too.
  EXPECT_DOUBLE_EQ(balance.start_fraction(TeamBalance::kContacts, 1, 3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(balance.start_fraction(TeamBalance::kContacts, 3, 3), 1.0);
}

TEST(TeamBalance, EachPhaseConvergesToTheThreadsSpeeds) {
  // Thread 0 is 1.5 × as fast as thread 1 in the contacts and 0.8 × in the spheres:
  // the balanced fractions are 0.6 / 0.4 and 4/9 / 5/9. Each re-weighting halves the
  // distance to them, so 40 intervals leave 2^-40 of it: 1e-9 is the rounding of
  // the sums, far above that and far below any useful split.
  TeamBalance balance;
  balance.prepare(2);
  run_team(balance, {1.5, 1.0}, {0.8, 1.0}, 40);
  EXPECT_NEAR(balance.weights(TeamBalance::kContacts)[0], 0.6, 1e-9);
  EXPECT_NEAR(balance.start_fraction(TeamBalance::kContacts, 1, 2), 0.6, 1e-9);
  EXPECT_NEAR(balance.weights(TeamBalance::kSpheres)[0], 4.0 / 9.0, 1e-9);
  EXPECT_NEAR(balance.weights(TeamBalance::kSpheres)[1], 5.0 / 9.0, 1e-9);
}

TEST(TeamBalance, OnlyWholeIntervalsMoveTheSplit) {
  TeamBalance balance;
  balance.prepare(2);
  run_team(balance, {2.0, 1.0}, {1.0, 1.0}, 0);
  for (std::uint64_t k = 1; k < TeamBalance::kInterval; ++k) {
    balance.record(TeamBalance::kContacts, 0, 0.5);
    balance.record(TeamBalance::kContacts, 1, 1.0);
    balance.end_step();
  }
  EXPECT_DOUBLE_EQ(balance.start_fraction(TeamBalance::kContacts, 1, 2), 0.5);
  balance.end_step();  // the interval's last step: half way to 2/3
  EXPECT_NEAR(balance.start_fraction(TeamBalance::kContacts, 1, 2), 0.5 * (0.5 + 2.0 / 3.0), 1e-12);
}

TEST(TeamBalance, AStalledThreadKeepsATenthOfAnEqualShare) {
  // Thread 1 a thousand times slower (the system stopped it): its fraction falls to
  // the floor, 0.1 / threads before normalising, and stays above zero.
  TeamBalance balance;
  balance.prepare(2);
  run_team(balance, {1000.0, 1.0}, {1.0, 1.0}, 40);
  const double w1 = balance.weights(TeamBalance::kContacts)[1];
  EXPECT_GT(w1, 0.04);
  EXPECT_LT(w1, 0.06);
}

TEST(TeamBalance, ANewTeamSizeStartsOver) {
  TeamBalance balance;
  balance.prepare(2);
  run_team(balance, {3.0, 1.0}, {1.0, 1.0}, 10);
  ASSERT_GT(balance.start_fraction(TeamBalance::kContacts, 1, 2), 0.7);
  balance.prepare(2);  // same size: kept
  EXPECT_GT(balance.start_fraction(TeamBalance::kContacts, 1, 2), 0.7);
  balance.prepare(3);
  EXPECT_DOUBLE_EQ(balance.start_fraction(TeamBalance::kContacts, 1, 3), 1.0 / 3.0);
}

}  // namespace
}  // namespace sandwall
