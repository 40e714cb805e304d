// libFuzzer target: the World state reader (specimens, checkpoints, snapshots) must
// turn any input into either a loaded World or an InputError — never a crash, a
// hang, a huge allocation or undefined behaviour. Inputs are states of a World
// without walls. The checksum is written over each input first, so that mutated
// inputs reach the checks behind it (a damaged file is otherwise refused there).
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "sandwall/core/error.hpp"
#include "sandwall/world/world.hpp"

namespace {

// The state file's checksum: FNV-1a over the bytes after the 16-byte magic.
void write_checksum(std::vector<char>& bytes) {
  if (bytes.size() < 16 + 8) return;
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 16; i < bytes.size() - 8; ++i) {
    hash ^= static_cast<unsigned char>(bytes[i]);
    hash *= 1099511628211ull;
  }
  std::memcpy(bytes.data() + bytes.size() - 8, &hash, sizeof hash);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sandwall_fuzz_state_" + std::to_string(getpid());
  std::vector<char> bytes(reinterpret_cast<const char*>(data), reinterpret_cast<const char*>(data) + size);
  write_checksum(bytes);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  try {
    sandwall::World world;
    world.settings.threads = 1;
    world.load_state(path);
    world.run(2);
  } catch (const sandwall::InputError&) {
  } catch (const sandwall::NumericalError&) {
  }
  return 0;
}
