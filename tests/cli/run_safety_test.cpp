// Nothing silently wrong: a loaded specimen takes the configuration's material and
// must match its grains; a resume must match its checkpoint's configuration; a run
// directory is neither clobbered nor shared; a sweep stops on Ctrl-C and continues;
// memory a configuration cannot have is refused by `check`; odd paths stay paths;
// bad command lines are one line and status 2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli/sandwall_process.hpp"
#include "test_support.hpp"

using sandwall::testing::fresh_temp_path;
using sandwall::testing::Outcome;
using sandwall::testing::read_all;
using sandwall::testing::temp_path;
using sandwall::testing::wait_exit;
using sandwall::testing::write_text;

namespace {

Outcome run(const std::string& args) { return sandwall::testing::run_sandwall(args); }

// A 200-grain triaxial to 0.2 % axial strain: a few seconds.
const std::string kTriaxial = std::string(SANDWALL_SOURCE_DIR) +
                              "/examples/triaxial/quick.toml --quiet --threads 1 --set grains.count=200 "
                              "--set triaxial.final_axial_strain=0.002";

nlohmann::json summary(const std::string& dir) { return nlohmann::json::parse(read_all(dir + "/summary.json")); }

// The prepared specimen every loading test starts from (made once).
const std::string& prepared() {
  static const std::string dir = [] {
    const std::string d = fresh_temp_path("safety_prepared");
    EXPECT_EQ(run("run " + kTriaxial + " --output " + d).status, 0);
    return d;
  }();
  return dir;
}

pid_t start(const std::vector<std::string>& args) { return sandwall::testing::start_sandwall(args); }

}  // namespace

// Item 1: the material of a loaded specimen is the configuration's.
TEST(LoadedSpecimen, TakesTheConfiguredFrictionAndReproducesItsRunWithout) {
  const std::string load = " --set specimen.load=\\\"" + prepared() + "/specimen.state\\\"";
  const std::string same = fresh_temp_path("safety_same"), other = fresh_temp_path("safety_friction");
  ASSERT_EQ(run("run " + kTriaxial + load + " --output " + same).status, 0);
  ASSERT_EQ(run("run " + kTriaxial + load + " --set material.friction_angle_deg=30 --output " + other).status, 0);
  EXPECT_EQ(read_all(same + "/series.csv"), read_all(prepared() + "/series.csv"));
  EXPECT_NE(summary(other)["state_hash"], summary(same)["state_hash"]) << "the friction was ignored";
  EXPECT_GT(summary(other)["phi_max_deg"].get<double>(), summary(same)["phi_max_deg"].get<double>());
}

// Item 3: the void ratio is that of the loaded grains; another seed, which would draw
// other grains and size another cube, is refused (it ran, with e0 0.84 for 0.74).
TEST(LoadedSpecimen, VoidRatioIsThatOfTheLoadedGrainsAndAnotherSeedIsRefused) {
  const std::string load = " --set specimen.load=\\\"" + prepared() + "/specimen.state\\\"";
  const std::string dir = fresh_temp_path("safety_e0");
  ASSERT_EQ(run("run " + kTriaxial + load + " --output " + dir).status, 0);
  EXPECT_EQ(summary(dir)["e0"], summary(prepared())["e0"]);
  const Outcome o = run("run " + kTriaxial + load + " --set run.seed=7 --output " + fresh_temp_path("safety_seed"));
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("run.seed = 7 here, 1 in the specimen"), std::string::npos) << o.output;
}

// Item 2: a loaded specimen's grains must be the configuration's.
TEST(LoadedSpecimen, OtherGrainsAreRefusedNamingTheKey) {
  const std::string load = " --set specimen.load=\\\"" + prepared() + "/specimen.state\\\"";
  const Outcome o =
      run("run " + kTriaxial + load + " --set grains.count=500 --output " + fresh_temp_path("safety_count"));
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("grains.count = 500 here, 200 in the specimen"), std::string::npos) << o.output;
}

// Item 2: a resume continues the run its checkpoint was written by, or refuses.
TEST(Resume, AnEditedOrEmptiedConfigurationIsRefused) {
  const std::string dir = fresh_temp_path("safety_resume");
  const pid_t pid =
      start({"run", std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml", "--quiet", "--threads", "1",
             "--set", "grains.count=300", "--set", "checkpoint.every_steps=2000", "--output", dir});
  ASSERT_TRUE(sandwall::testing::wait_for_file(dir + "/checkpoint/driver.json", pid));
  kill(pid, SIGINT);
  ASSERT_EQ(wait_exit(pid), 130);
  const std::string file = dir + "/config.effective.toml";
  const std::string original = read_all(file);
  std::string edited = original;
  const auto at = edited.find("confining_stress = 200000.0");
  ASSERT_NE(at, std::string::npos) << original;
  edited.replace(at, 27, "confining_stress = 300000.0");
  write_text(file, edited);
  Outcome o = run("resume " + dir + " --quiet");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("triaxial.confining_stress = 300000.0 now, 200000.0 then"), std::string::npos) << o.output;
  write_text(file, "");
  o = run("resume " + dir + " --quiet");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("not the effective configuration of a run"), std::string::npos) << o.output;
  // Restored, it resumes; a thread count is free to change, on the command line too.
  write_text(file, original);
  EXPECT_EQ(run("resume " + dir + " --quiet --threads 2").status, 0);
  EXPECT_EQ(read_all(file), original);  // the record keeps the run's own configuration
}

// Item 4: an existing run is not replaced unless asked, and never what it did not write.
TEST(RunDirectory, AnExistingRunIsKeptUnlessOverwriteRemovesOnlyARunsFiles) {
  const std::string dir = fresh_temp_path("safety_existing");
  ASSERT_EQ(run("run " + kTriaxial + " --output " + dir).status, 0);
  write_text(dir + "/notes.txt", "mine");
  const std::string series = read_all(dir + "/series.csv");
  const Outcome o = run("run " + kTriaxial + " --output " + dir);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("--overwrite"), std::string::npos) << o.output;
  EXPECT_EQ(read_all(dir + "/series.csv"), series);
  EXPECT_TRUE(std::filesystem::exists(dir + "/plots"));
  ASSERT_EQ(run("run " + kTriaxial + " --set triaxial.final_axial_strain=0.0015 --overwrite --output " + dir).status,
            0);
  EXPECT_NE(read_all(dir + "/series.csv"), series);
  EXPECT_EQ(read_all(dir + "/notes.txt"), "mine");
}

// Item 5: a second process into a run directory in use is refused, naming the first.
TEST(RunDirectory, ASecondRunIntoADirectoryInUseIsRefused) {
  const std::string dir = fresh_temp_path("safety_lock");
  const pid_t first = start({"run", std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml", "--quiet",
                             "--threads", "1", "--set", "grains.count=300", "--output", dir});
  ASSERT_TRUE(sandwall::testing::wait_for_file(dir + "/log.txt", first));
  const Outcome o = run("run " + kTriaxial + " --overwrite --output " + dir);
  const Outcome r = run("resume " + dir);
  kill(first, SIGINT);
  EXPECT_EQ(wait_exit(first), 130);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("in use by another sandwall process (pid " + std::to_string(first)), std::string::npos)
      << o.output;
  EXPECT_EQ(r.status, 2) << r.output;
}

// Item 6: Ctrl-C stops a sweep (status 130, variants checkpointed); rerun, it finishes.
TEST(Sweep, InterruptStopsItAndARerunContinues) {
  const std::string dir = fresh_temp_path("safety_sweep");
  const std::string config = std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml";
  const std::vector<std::string> args{"sweep",
                                      config,
                                      "--quiet",
                                      "--jobs",
                                      "1",
                                      "--set",
                                      "grains.count=300",
                                      "--set",
                                      "checkpoint.every_steps=2000",
                                      "--vary",
                                      "material.friction_angle_deg=18,20",
                                      "--output",
                                      dir};
  const pid_t pid = start(args);
  ASSERT_TRUE(sandwall::testing::wait_for_file(dir + "/friction_angle_deg=18/checkpoint/driver.json", pid));
  kill(pid, SIGINT);  // the sweep alone, not its process group
  EXPECT_EQ(wait_exit(pid), 130);
  EXPECT_FALSE(std::filesystem::exists(dir + "/friction_angle_deg=20/log.txt")) << "a variant started after Ctrl-C";
  EXPECT_TRUE(std::filesystem::exists(dir + "/friction_angle_deg=18/checkpoint/driver.json"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/table.csv"));
  EXPECT_EQ(wait_exit(start(args)), 0);
  EXPECT_NE(read_all(dir + "/friction_angle_deg=18/log.txt").find("resumed from checkpoint"), std::string::npos);
  EXPECT_NE(read_all(dir + "/table.csv").find("20,"), std::string::npos);
}

// Item 8: what cannot fit the machine is refused by `check`, with the estimate.
TEST(Check, AConfigurationBeyondTheMachinesMemoryIsRefused) {
  const std::string triaxial = std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml";
  Outcome o = run("check " + triaxial + " --set grains.count=100000000");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("GB of memory"), std::string::npos) << o.output;
  o = run("check " + std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_Rn1.toml --set box.length_d50=1e9");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("box.length_d50"), std::string::npos) << o.output;
  // The dimension that makes the box too large is the one named (it blamed box.length_d50).
  o = run("check " + std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_Rn1.toml --set box.width_d50=1e9");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("key 'box.width_d50'"), std::string::npos) << o.output;
}

// Item 9: a path with a quote and a backslash is the directory the run writes into.
TEST(RunDirectory, AnOddPathIsTakenAsItIs) {
  const std::string base = fresh_temp_path("safety_odd");
  std::filesystem::create_directories(base);
  const std::string odd = base + "/a\"b\\u0041c";
  ASSERT_EQ(run("run " + kTriaxial + " --output '" + odd + "'").status, 0);
  EXPECT_TRUE(std::filesystem::exists(odd + "/summary.json"));
  const toml::table t = toml::parse_file(odd + "/config.effective.toml");
  EXPECT_EQ(t["run"]["output"].value<std::string>(), odd);
}

// Item 10: `check` refuses what `run` would; the command line's errors are one line.
TEST(Check, RefusesWhatRunWouldRefuse) {
  const std::string wall = std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_Rn1.toml";
  const std::string triaxial = std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml";
  for (const std::string& bad : {
           wall + " --set box.height_d50=0.5",
           wall + " --set box.length_d50=0.5",
           wall + " --set specimen.load=\\\"/nonexistent/specimen.state\\\"",
           triaxial + " --set specimen.load=\\\"/nonexistent/specimen.state\\\"",
           triaxial + " --set run.output=\\\"\\\"",
           triaxial + " --set material.density=1e-3",
           triaxial + " --set material.contact_model=\\\"hertz_mindlin\\\" --set material.stiffness_ratio=1",
       }) {
    const Outcome o = run("check " + bad);
    EXPECT_EQ(o.status, 2) << bad << "\n" << o.output;
  }
}

TEST(Cli, ParseErrorsAreOneLineAndStatusTwo) {
  for (const std::string& bad : {std::string("run --threads abc x.toml"), std::string("run"),
                                 std::string("run x.toml --threads -3"), std::string("--threads -1")}) {
    const Outcome o = run(bad);
    EXPECT_EQ(o.status, 2) << bad << "\n" << o.output;
    EXPECT_EQ(std::count(o.output.begin(), o.output.end(), '\n'), 1) << bad << "\n" << o.output;
  }
}

TEST(Cli, ADuplicatedSphereInAPackingNamesItsLine) {
  const std::string path = temp_path("safety_duplicate.txt");
  write_text(path, "# box 1 1 1\n0.5 0.5 0.5 0.1\n0.2 0.2 0.2 0.1\n0.5 0.5 0.5 0.1\n");
  const Outcome o = run("bench --steps 1 --packing " + path);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find(path + ":4: a sphere at the same centre as the one of line 2"), std::string::npos)
      << o.output;
}
