// libFuzzer target: the STL reader (ASCII and binary, welding, connectivity) must turn
// any input into either a mesh or an InputError.
#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/walls/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/sandwall_fuzz_stl_" + std::to_string(getpid());
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    sandwall::read_stl(path);
  } catch (const sandwall::InputError&) {
  }
  return 0;
}
