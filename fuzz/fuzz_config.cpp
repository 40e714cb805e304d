// libFuzzer target: a configuration file — TOML parsing and the whole schema check of
// every scenario — must end in "valid" or an InputError, whatever the text.
#include <cstdint>
#include <string>

#include "sandwall/core/error.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    sandwall::Config config = sandwall::Config::from_string(text, "fuzz.toml");
    sandwall::run_scenario(config, /*check_only=*/true, /*progress=*/false, /*plots=*/false);
  } catch (const sandwall::InputError&) {
  }
  return 0;
}
