// Packing files: round trip, and every kind of bad line is an error that names the
// file and the line.
#include "sandwall/io/packing_file.hpp"

#include <gtest/gtest.h>

#include "sandwall/core/error.hpp"
#include "test_support.hpp"

using namespace sandwall;
using sandwall::testing::temp_path;
using sandwall::testing::write_text;

namespace {

std::string error_of(const std::string& text, const std::string& name) {
  const std::string path = temp_path(name);
  write_text(path, text);
  try {
    read_packing(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(PackingFile, RoundTripKeepsNineDigits) {
  Packing p;
  p.box = {1e-2, 2e-2, 3e-2};
  p.centres = {{1.234567891e-3, 2e-3, 3e-3}, {4e-3, 5e-3, 6e-3}};
  p.radii = {4.351091203e-04, 2.5e-4};
  const std::string path = temp_path("roundtrip.txt");
  write_packing(path, p);
  const Packing q = read_packing(path);
  ASSERT_EQ(q.centres.size(), 2u);
  EXPECT_DOUBLE_EQ(q.box.y, 2e-2);
  EXPECT_DOUBLE_EQ(q.centres[0].x, 1.234567891e-3);
  EXPECT_DOUBLE_EQ(q.radii[0], 4.351091203e-04);
}

TEST(PackingFile, ReadsTheBenchmarkPacking) {
  const Packing p = read_packing(std::string(SANDWALL_SOURCE_DIR) + "/bench/packing_5000.txt");
  EXPECT_EQ(p.centres.size(), 5000u);
  EXPECT_NEAR(p.box.x, 1.007494971e-02, 1e-12);
}

TEST(PackingFile, UnreadableFileNamesThePath) {
  try {
    read_packing("/nonexistent/dir/packing.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/packing.txt"), std::string::npos);
  }
}

TEST(PackingFile, NegativeRadiusNamesFileAndLine) {
  const auto msg = error_of("# box 1 1 1\n0.1 0.1 0.1 0.01\n0.2 0.2 0.2 -0.01\n", "negative.txt");
  EXPECT_NE(msg.find("negative.txt:3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("radius must be positive"), std::string::npos) << msg;
}

TEST(PackingFile, NaNNamesFileAndLine) {
  const auto msg = error_of("# box 1 1 1\n0.1 nan 0.1 0.01\n", "nan.txt");
  EXPECT_NE(msg.find("nan.txt:2:"), std::string::npos) << msg;
}

TEST(PackingFile, GarbageLineNamesFileAndLine) {
  const auto msg = error_of("# box 1 1 1\n0.1 0.1 0.1 0.01\n\nthis is not a sphere\n", "garbage.txt");
  EXPECT_NE(msg.find("garbage.txt:4:"), std::string::npos) << msg;
}

TEST(PackingFile, MissingBoxHeaderIsAnError) {
  const auto msg = error_of("0.1 0.1 0.1 0.01\n", "nobox.txt");
  EXPECT_NE(msg.find("box"), std::string::npos) << msg;
}
