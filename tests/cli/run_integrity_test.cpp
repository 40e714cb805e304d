// Nothing silently wrong, part 2: a path reaches the plotting scripts as one argument
// whatever characters it holds (no shell sees it) and a failed plot is an error;
// --overwrite removes only what sandwall wrote; `check` verifies the specimen it
// names; `analyze` of a missing directory creates nothing; a closed stdout does not end
// a run; a file path a run reads is recorded absolute; a full disk has its own status.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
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

const std::string kTriaxialFile = std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml";
// A 200-grain triaxial to 0.2 % axial strain: a few seconds.
const std::vector<std::string> kTriaxial{
    kTriaxialFile, "--quiet",          "--threads", "1",
    "--set",       "grains.count=200", "--set",     "triaxial.final_axial_strain=0.002"};

// `sandwall run` of the small triaxial into `dir` (any characters), without a shell.
int run_triaxial(const std::string& dir, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"run"};
  args.insert(args.end(), kTriaxial.begin(), kTriaxial.end());
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--output", dir});
  return wait_exit(sandwall::testing::start_sandwall(args));
}

// The small triaxial, run once for the tests that only read it: one per test, as ctest
// runs the tests of this file as processes of their own, side by side.
const std::string& finished_run() {
  static const std::string dir = [] {
    const std::string d = fresh_temp_path(std::string("integrity_run_") +
                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
    EXPECT_EQ(run_triaxial(d), 0);
    return d;
  }();
  return dir;
}

bool have_matplotlib() { return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0; }

}  // namespace

// The report's injection: a quote in --output ran `touch` through the plotting step's shell.
TEST(Plots, AQuoteInTheRunDirectoryIsNotAShellCommand) {
  if (!have_matplotlib()) GTEST_SKIP() << "no Python with matplotlib";
  const std::string base = fresh_temp_path("integrity_injection");
  std::filesystem::create_directories(base);
  const std::string dir = base + "/inj';touch " + base + "/INJECTED;'x";
  ASSERT_EQ(run_triaxial(dir), 0);
  EXPECT_FALSE(std::filesystem::exists(base + "/INJECTED")) << "a path was run as a command";
  EXPECT_TRUE(std::filesystem::exists(dir + "/plots/triaxial.png"));
}

// A property: run directories named with every printable ASCII character (but '/',
// the separator) get their pictures from `sandwall plot`, and its output says where.
TEST(Plots, PathsOfEveryPrintableCharacterReachThePlotsIntact) {
  if (!have_matplotlib()) GTEST_SKIP() << "no Python with matplotlib";
  const std::string base = fresh_temp_path("integrity_printable");
  std::filesystem::create_directories(base);
  std::string printable;
  for (char c = ' '; c <= '~'; ++c)
    if (c != '/') printable += c;
  // Each character first, last and in the middle of a name somewhere.
  for (const std::string& name : {printable, std::string(printable.rbegin(), printable.rend()),
                                  "-" + printable.substr(47) + printable.substr(0, 47), std::string(" leading space"),
                                  std::string("-starts-like-an-option"), std::string("$(touch x)`touch y`")}) {
    SCOPED_TRACE(name);
    const std::string dir = base + "/" + name;
    std::filesystem::copy(finished_run(), dir, std::filesystem::copy_options::recursive);
    std::filesystem::remove_all(dir + "/plots");
    const pid_t pid = sandwall::testing::start_sandwall({"plot", dir});
    EXPECT_EQ(wait_exit(pid), 0);
    EXPECT_TRUE(std::filesystem::exists(dir + "/plots/triaxial.png"));
  }
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(base)) left.push_back(entry.path().filename());
  EXPECT_EQ(left.size(), 6u) << "a name made a file of its own";
}

// A plotting script that fails is an error with its own status and its reason, not
// "pictures in …".
TEST(Plots, AFailedPlotIsAnErrorWithItsReason) {
  if (!have_matplotlib()) GTEST_SKIP() << "no Python with matplotlib";
  const std::string dir = fresh_temp_path("integrity_failed_plot");
  std::filesystem::copy(finished_run(), dir, std::filesystem::copy_options::recursive);
  write_text(dir + "/series.csv", "not,a,series\nx,y\n");
  const Outcome o = run("plot " + dir);
  EXPECT_EQ(o.status, 5) << o.output;
  EXPECT_NE(o.output.find("tools/plot/triaxial.py failed: "), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("pictures in"), std::string::npos) << o.output;
}

// The report's case: vtk/mine.vtu, plots/my_figure.png and analysis/mine.csv were
// removed by --overwrite of a run that never writes vtk/ or analysis/.
TEST(RunDirectory, OverwriteKeepsEveryFileSandwallDidNotWrite) {
  const std::string dir = fresh_temp_path("integrity_overwrite");
  ASSERT_EQ(run_triaxial(dir), 0);
  const std::vector<std::string> mine{"vtk/mine.vtu",         "plots/my_figure.png",  "analysis/mine.csv",
                                      "checkpoint/notes.txt", "snapshots/mine.state", "mine.txt"};
  for (const std::string& f : mine) {
    std::filesystem::create_directories(std::filesystem::path(dir + "/" + f).parent_path());
    write_text(dir + "/" + f, "mine");
  }
  // What an earlier run of sandwall left there goes.
  const std::vector<std::string> ours{"vtk/spheres_0003.vtu",
                                      "vtk/walls.pvd",
                                      "snapshots/peak.state",
                                      "analysis/peak.json",
                                      "checkpoint/state-000000001000.bin",
                                      "failure.state",
                                      "export/specimen_yade.txt"};
  for (const std::string& f : ours) {
    std::filesystem::create_directories(std::filesystem::path(dir + "/" + f).parent_path());
    write_text(dir + "/" + f, "stale");
  }
  std::filesystem::create_directories(dir + "/empty_mine");  // a folder of the user's, empty
  ASSERT_EQ(run_triaxial(dir, {"--overwrite"}), 0);
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/empty_mine"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/export")) << "the run's own folder, emptied, goes";
  for (const std::string& f : mine) EXPECT_EQ(read_all(dir + "/" + f), "mine") << f << " was removed";
  for (const std::string& f : ours) EXPECT_FALSE(std::filesystem::exists(dir + "/" + f)) << f << " was kept";
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  const std::string log = read_all(dir + "/log.txt");
  EXPECT_NE(log.find("--overwrite kept what sandwall did not write: analysis/mine.csv, checkpoint/notes.txt, "
                     "mine.txt, plots/my_figure.png, snapshots/mine.state, vtk/mine.vtu"),
            std::string::npos)
      << log;
}

// `check` loads and verifies what it names, as `run` would: a damaged state, a record
// edited beside it, and a specimen of other grains are refused.
TEST(Check, VerifiesTheSpecimenItLoads) {
  const std::string dir = fresh_temp_path("integrity_check");
  std::filesystem::copy(finished_run(), dir, std::filesystem::copy_options::recursive);
  const std::string check =
      "check " + kTriaxialFile + " --set grains.count=200 --set specimen.load=\\\"" + dir + "/specimen.state\\\"";
  ASSERT_EQ(run(check).status, 0) << run(check).output;

  std::string state = read_all(dir + "/specimen.state");
  const std::string good_state = state;
  state[state.size() / 2] = static_cast<char>(state[state.size() / 2] ^ 0x01);
  write_text(dir + "/specimen.state", state);
  Outcome o = run(check);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("checksum mismatch"), std::string::npos) << o.output;
  std::ofstream(dir + "/specimen.state", std::ios::binary) << good_state;

  const std::string record = read_all(dir + "/specimen.state.json");
  auto j = nlohmann::json::parse(record);
  j["solid_volume"] = j["solid_volume"].get<double>() * 1.01;
  write_text(dir + "/specimen.state.json", j.dump(2));
  o = run(check);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("specimen.state.json: its checksum does not match"), std::string::npos) << o.output;
  write_text(dir + "/specimen.state.json", record);

  o = run("check " + kTriaxialFile + " --set grains.count=300 --set specimen.load=\\\"" + dir + "/specimen.state\\\"");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("grains.count = 300 here, 200 in the specimen"), std::string::npos) << o.output;
}

TEST(Analyze, AMissingDirectoryIsAnErrorAndIsNotCreated) {
  const std::string dir = fresh_temp_path("integrity_no_such_run");
  const Outcome o = run("analyze " + dir);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("no such run directory"), std::string::npos) << o.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
  const Outcome t = run("analyze " + finished_run());
  EXPECT_EQ(t.status, 2) << t.output;
  EXPECT_NE(t.output.find("this run is a triaxial test"), std::string::npos) << t.output;
}

// `sandwall run … | head`: the reader goes, the run goes on to its end.
TEST(Run, AClosedStdoutDoesNotEndTheRun) {
  const std::string dir = fresh_temp_path("integrity_sigpipe");
  int pipe_fds[2];
  ASSERT_EQ(pipe(pipe_fds), 0);
  close(pipe_fds[0]);  // nobody reads
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(pipe_fds[1], STDOUT_FILENO);
    execl(SANDWALL_BINARY, SANDWALL_BINARY, "run", kTriaxialFile.c_str(), "--threads", "1", "--set", "grains.count=200",
          "--set", "triaxial.final_axial_strain=0.002", "--output", dir.c_str(), nullptr);
    _exit(127);
  }
  close(pipe_fds[1]);
  EXPECT_EQ(wait_exit(pid), 0) << "the run ended on its closed stdout";
  EXPECT_TRUE(std::filesystem::exists(dir + "/summary.json"));
  EXPECT_NE(read_all(dir + "/log.txt").find("φ_max"), std::string::npos) << "the log stopped";
}

// A relative specimen.load is the file the run started with from any directory: its
// record names it absolute.
TEST(RunDirectory, ARelativeSpecimenPathIsRecordedAbsolute) {
  const std::string base = fresh_temp_path("integrity_relative");
  std::filesystem::create_directories(base);
  std::filesystem::copy(finished_run(), base + "/prepared", std::filesystem::copy_options::recursive);
  const std::string cmd = "cd '" + base + "' && " + SANDWALL_BINARY + " run " + kTriaxialFile +
                          " --quiet --threads 1 --set grains.count=200 --set triaxial.final_axial_strain=0.002 "
                          "--set 'specimen.load=\"prepared/specimen.state\"' --output loaded > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const toml::table t = toml::parse_file(base + "/loaded/config.effective.toml");
  EXPECT_EQ(t["specimen"]["load"].value<std::string>(),
            std::filesystem::path(base + "/prepared/specimen.state").lexically_normal().string());
}
