// libFuzzer target: the packing file reader must turn any input into either a packing
// or an InputError — never a crash, a hang or undefined behaviour.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/io/packing_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sandwall_fuzz_packing_" + std::to_string(getpid());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    sandwall::read_packing(path);
  } catch (const sandwall::InputError&) {
  }
  return 0;
}
