// The command line: clear errors for bad input (named file and line, exit status 2),
// and the benchmark prints its figure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "test_support.hpp"

using sandwall::testing::temp_path;
using sandwall::testing::write_text;

namespace {

struct Outcome {
  int status;
  std::string output;
};

Outcome run(const std::string& args) {
  const std::string cmd = std::string(SANDWALL_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 512> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe)) out += buf.data();
  const int raw = pipe ? pclose(pipe) : -1;
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, out};
}

}  // namespace

TEST(Cli, BadPackingIsAClearErrorNamingFileAndLine) {
  const std::string path = temp_path("cli_bad.txt");
  write_text(path, "# box 1 1 1\n0.5 0.5 0.5 0.1\n0.2 0.2 0.2 -1\n");
  const Outcome o = run("bench --steps 1 --packing " + path);
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find(path + ":3:"), std::string::npos) << o.output;
}

TEST(Cli, MissingPackingIsAClearError) {
  const Outcome o = run("bench --steps 1 --packing /nonexistent/packing.txt");
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_NE(o.output.find("/nonexistent/packing.txt"), std::string::npos) << o.output;
}

TEST(Cli, UnknownOptionIsRejected) {
  const Outcome o = run("bench --stpes 10");
  EXPECT_NE(o.status, 0);
  EXPECT_NE(o.output.find("stpes"), std::string::npos) << o.output;
}

TEST(Cli, BenchPrintsParticleStepsPerSecond) {
  const Outcome o = run("bench --steps 20 --warmup 5 --threads 1");
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("particle_steps_per_s="), std::string::npos) << o.output;
}
