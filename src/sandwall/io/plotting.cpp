#include "sandwall/io/plotting.hpp"

#include <cstdlib>
#include <filesystem>

#include "sandwall/io/output_rank.hpp"

#ifndef SANDWALL_SOURCE_DIR
#define SANDWALL_SOURCE_DIR "."
#endif

namespace sandwall {

namespace {
std::string python_with_matplotlib() {
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    const std::string probe = std::string(candidate) + " -c 'import matplotlib' >/dev/null 2>&1";
    if (std::system(probe.c_str()) == 0) return candidate;
  }
  return {};
}
}  // namespace

std::string run_plot_script(const std::string& script, const std::string& arguments) {
  if (!writes_run_files()) return "plots: drawn by the process that writes the run's files";
  std::string path = "tools/plot/" + script;
  if (!std::filesystem::exists(path)) path = std::string(SANDWALL_SOURCE_DIR) + "/tools/plot/" + script;
  if (!std::filesystem::exists(path)) return "plots: skipped (tools/plot/" + script + " not found)";
  const std::string python = python_with_matplotlib();
  if (python.empty()) return "plots: skipped — no Python with matplotlib found (install Debian's python3-matplotlib)";
  const std::string cmd = python + " " + path + " " + arguments + " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0 ? "plots: written by tools/plot/" + script
                                       : "plots: tools/plot/" + script + " failed (run it by hand to see why)";
}

}  // namespace sandwall
