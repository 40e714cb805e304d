// A full disk is a clear error, and the last good state file survives it. The test
// mounts a small tmpfs (root only); where mounting is not permitted it is skipped.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "sandwall/core/error.hpp"
#include "sandwall/io/packing_file.hpp"
#include "test_support.hpp"

using namespace sandwall;
using namespace sandwall::testing;

namespace {

struct SmallDisk {
  std::string path;
  bool mounted = false;
  explicit SmallDisk(const std::string& size) : path(temp_path("small_disk")) {
    std::filesystem::create_directories(path);
    mounted = mount("tmpfs", path.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted) umount(path.c_str());
  }
};

World small_world() {
  const Packing packing = read_packing(std::string(SANDWALL_SOURCE_DIR) + "/bench/packing_5000.txt");
  World w;
  w.settings.threads = 1;
  w.add_material(table1());
  for (std::size_t i = 0; i < 300; ++i) w.add_sphere(packing.centres[i], packing.radii[i]);
  w.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  w.prepare();
  return w;
}

}  // namespace

TEST(FullDisk, StateWriteFailsClearlyAndKeepsTheLastGoodFile) {
  SmallDisk disk("256k");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  World w = small_world();
  w.run(10);
  const std::string state = disk.path + "/state.bin";
  w.save_state(state);  // fits
  const std::uint64_t hash_saved = w.state_hash();
  // Fill the disk.
  {
    std::ofstream filler(disk.path + "/filler", std::ios::binary);
    std::string block(4096, 'x');
    for (int i = 0; i < 1000 && filler; ++i) filler.write(block.data(), block.size());
  }
  w.run(10);
  try {
    w.save_state(state);
    FAIL() << "writing to a full disk must fail";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("disk full"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(state + ".tmp")) << "the partial file is removed";
  World back = small_world();
  back.load_state(state);  // the last good state is intact
  EXPECT_EQ(back.state_hash(), hash_saved);
}

TEST(FullDisk, RunIntoAFullDiskIsAClearErrorNotACrash) {
  SmallDisk disk("64k");
  if (!disk.mounted) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const std::string cmd = std::string(SANDWALL_BINARY) + " run " + SANDWALL_SOURCE_DIR +
                          "/examples/triaxial/quick.toml --quiet --set grains.count=300 --output " + disk.path +
                          "/run > " + temp_path("full_disk.log") + " 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 4) << "the status of an I/O failure";
  std::ifstream log(temp_path("full_disk.log"));
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("disk full"), std::string::npos) << text;
}
