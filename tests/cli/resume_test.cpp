// Nothing lost: a triaxial run killed with SIGKILL mid-shear, or stopped with SIGINT,
// and resumed ends with the same series.csv (byte for byte) and the same state hash
// as a run that was never interrupted.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "test_support.hpp"

using sandwall::testing::read_all;
using sandwall::testing::temp_path;

namespace {

const std::string kQuick = std::string(SANDWALL_SOURCE_DIR) + "/examples/triaxial/quick.toml";

// Starts `sandwall run` on the quick triaxial test in the background.
pid_t start_run(const std::string& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl(SANDWALL_BINARY, SANDWALL_BINARY, "run", kQuick.c_str(), "--output", dir.c_str(), "--quiet", "--threads", "2",
          "--set", "grains.count=400", "--set", "checkpoint.every_steps=2000", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

int run_to_end(const std::string& args) {
  const std::string cmd = std::string(SANDWALL_BINARY) + " " + args + " > /dev/null 2>&1";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Waits until the run has written a checkpoint and recorded some more of the series.
bool wait_for_checkpoint(const std::string& dir) {
  for (int i = 0; i < 1200; ++i) {
    if (std::filesystem::exists(dir + "/checkpoint/driver.json")) {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

struct Reference {
  std::string series, hash;
};
const Reference& uninterrupted() {
  static const Reference ref = [] {
    const std::string dir = temp_path("resume_reference");
    std::filesystem::remove_all(dir);
    EXPECT_EQ(wait_exit(start_run(dir)), 0);
    return Reference{read_all(dir + "/series.csv"),
                     nlohmann::json::parse(read_all(dir + "/summary.json"))["state_hash"].get<std::string>()};
  }();
  return ref;
}

}  // namespace

TEST(Resume, KilledRunResumesBitForBit) {
  const Reference& ref = uninterrupted();
  const std::string dir = temp_path("resume_killed");
  std::filesystem::remove_all(dir);
  const pid_t pid = start_run(dir);
  ASSERT_TRUE(wait_for_checkpoint(dir)) << "no checkpoint was written";
  kill(pid, SIGKILL);
  EXPECT_EQ(wait_exit(pid), -SIGKILL) << "the run finished before it could be killed";
  ASSERT_FALSE(std::filesystem::exists(dir + "/summary.json"));
  ASSERT_EQ(run_to_end("resume " + dir + " --quiet"), 0);
  EXPECT_EQ(read_all(dir + "/series.csv"), ref.series);
  EXPECT_EQ(nlohmann::json::parse(read_all(dir + "/summary.json"))["state_hash"].get<std::string>(), ref.hash);
  EXPECT_FALSE(std::filesystem::exists(dir + "/checkpoint")) << "a finished run keeps no checkpoint";
}

TEST(Resume, InterruptWritesACheckpointStopsCleanlyAndResumesBitForBit) {
  const Reference& ref = uninterrupted();
  const std::string dir = temp_path("resume_interrupted");
  std::filesystem::remove_all(dir);
  const pid_t pid = start_run(dir);
  ASSERT_TRUE(wait_for_checkpoint(dir));
  kill(pid, SIGINT);
  EXPECT_EQ(wait_exit(pid), 130);
  ASSERT_TRUE(std::filesystem::exists(dir + "/checkpoint/driver.json"));
  ASSERT_EQ(run_to_end("resume " + dir + " --quiet"), 0);
  EXPECT_EQ(read_all(dir + "/series.csv"), ref.series);
  EXPECT_EQ(nlohmann::json::parse(read_all(dir + "/summary.json"))["state_hash"].get<std::string>(), ref.hash);
}

TEST(Resume, FinishedOrForeignDirectoryIsAClearError) { EXPECT_EQ(run_to_end("resume /nonexistent/run"), 2); }
