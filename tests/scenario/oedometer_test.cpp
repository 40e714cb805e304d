// Small but real runs of the oedometer test, the test written on the one lab-test
// skeleton (docs/engine.md "Lab-test stages").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "sandwall/core/error.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/io/series_table.hpp"
#include "sandwall/scenarios/scenario.hpp"
#include "test_support.hpp"

using namespace sandwall;
using sandwall::testing::read_all;
using sandwall::testing::temp_path;

namespace {

// The quick example (500 grains, 50 → 800 → 50 kPa at I = 1e-3), into `dir`.
std::string run_quick(const std::string& dir, const std::vector<std::string>& extra = {}) {
  Config c = Config::from_file(std::string(SANDWALL_SOURCE_DIR) + "/examples/oedometer/quick.toml");
  c.set("run.output=\"" + dir + "\"");
  c.set("run.threads=2");
  for (const auto& e : extra) c.set(e);
  std::filesystem::remove_all(dir);
  return run_scenario(c, false, false, false);
}

}  // namespace

TEST(Oedometer, LoadsToTheMaximumAndUnloadsWithTheSandsK0AndStifferUnloading) {
  const std::string dir = run_quick(temp_path("oedometer_quick"), {"oedometer.jaky_friction_deg=40"});
  const auto summary = nlohmann::json::parse(read_all(dir + "/summary.json"));
  const SeriesTable series = SeriesTable::read(dir + "/series.csv");
  const std::vector<double> sv = series.column("sigma_v_Pa"), e = series.column("void_ratio"),
                            unloading = series.column("unloading"), k0 = series.column("K0");
  ASSERT_GT(series.rows(), 100u);
  // The turn falls on the first record past σv,max (records 5e-5 of strain apart, at
  // M ≈ 70 MPa 3.5 kPa of σv); the end on the first past the unloading stress.
  const double max = summary["max_stress_kPa"].get<double>();
  EXPECT_GE(max, 800.0);
  EXPECT_LT(max, 800.0 + 10.0);
  EXPECT_LE(sv.back(), 50e3);
  EXPECT_EQ(unloading.back(), 1.0);
  // Loading packs the grains closer; what unloading gives back is less (the loop of
  // the e–log σv curve): e at the end lies between e at the maximum and e0.
  const double e0 = summary["e0"].get<double>(), e_max = summary["e_at_max"].get<double>();
  EXPECT_LT(e_max, e0);
  EXPECT_GT(e.back(), e_max);
  EXPECT_LT(e.back(), e0);
  // The isotropic preparation starts at K0 = 1; loaded one-dimensionally the lateral
  // stress falls behind: a sand's normally consolidated K0 (0.3–0.5 for φ of
  // 30°–45°), and on unloading the locked-in lateral stress raises it above 1.
  EXPECT_NEAR(k0.front(), 1.0, 0.01);
  const double k0_loading = summary["K0_loading"].get<double>();
  EXPECT_GT(k0_loading, 0.3);
  EXPECT_LT(k0_loading, 0.5);
  EXPECT_GT(summary["K0_unloaded"].get<double>(), 1.0);
  EXPECT_NEAR(summary["K0_jaky"].get<double>(), 1.0 - std::sin(40.0 * M_PI / 180.0), 1e-12);
  // Unloading is stiffer than loading, and the swelling index below the compression one.
  EXPECT_GT(summary["constrained_modulus_unloading_MPa"].get<double>(),
            summary["constrained_modulus_loading_MPa"].get<double>());
  EXPECT_GT(summary["compression_index_Cc"].get<double>(), summary["swelling_index_Cs"].get<double>());
  EXPECT_GT(summary["swelling_index_Cs"].get<double>(), 0.0);
}

TEST(Oedometer, SameBitsForOneAndTwoThreadsAndFromItsSavedSpecimen) {
  const std::string one = run_quick(temp_path("oedometer_one_thread"), {"run.threads=1"});
  const std::string two = run_quick(temp_path("oedometer_two_threads"));
  EXPECT_EQ(read_all(one + "/series.csv"), read_all(two + "/series.csv"));
  const auto hash = [](const std::string& dir) {
    return nlohmann::json::parse(read_all(dir + "/summary.json"))["state_hash"].get<std::string>();
  };
  EXPECT_EQ(hash(one), hash(two));
  // A specimen saved by one run, loaded by another: the loading is the same.
  const std::string loaded = run_quick(temp_path("oedometer_loaded"), {"specimen.load=\"" + one + "/specimen.state\""});
  EXPECT_EQ(read_all(one + "/series.csv"), read_all(loaded + "/series.csv"));
  EXPECT_EQ(hash(one), hash(loaded));
}

TEST(Oedometer, ContradictoryStressesAreRefusedByCheck) {
  Config c = Config::from_file(std::string(SANDWALL_SOURCE_DIR) + "/examples/oedometer/quick.toml");
  c.set("oedometer.max_stress=40e3");
  try {
    run_scenario(c, true, false, false);
    FAIL() << "a maximum below the initial stress was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("oedometer.max_stress"), std::string::npos) << e.what();
  }
}
