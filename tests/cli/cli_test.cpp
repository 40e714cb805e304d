// The command line: clear errors for bad input (named file and line, exit status 2),
// and the benchmark prints its figure.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "cli/sandwall_process.hpp"
#include "test_support.hpp"

using sandwall::testing::Outcome;
using sandwall::testing::temp_path;
using sandwall::testing::write_text;

namespace {

Outcome run(const std::string& args) { return sandwall::testing::run_sandwall(args); }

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
