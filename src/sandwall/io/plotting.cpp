#include "sandwall/io/plotting.hpp"

#include <filesystem>

#include "sandwall/io/child_process.hpp"
#include "sandwall/io/output_rank.hpp"

#ifndef SANDWALL_SOURCE_DIR
#define SANDWALL_SOURCE_DIR "."
#endif

namespace sandwall {

namespace {
std::string python_with_matplotlib() {
  for (const char* candidate : {"/usr/bin/python3", "python3"})
    if (run_child({candidate, "-c", "import matplotlib"}).succeeded()) return candidate;
  return {};
}

// The last non-empty line a failed script wrote to stderr (a traceback ends with the
// exception), or its exit status when it wrote nothing.
std::string failure_reason(const ChildOutcome& outcome) {
  std::string text = outcome.error_tail;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ' || text.back() == '\r')) text.pop_back();
  const std::size_t from = text.rfind('\n');
  std::string last = from == std::string::npos ? text : text.substr(from + 1);
  if (!last.empty()) return last;
  return outcome.status >= 0 ? "exit status " + std::to_string(outcome.status) : "killed by a signal";
}
}  // namespace

PlotOutcome run_plot_script(const std::string& script, const std::vector<std::string>& arguments) {
  using Kind = PlotOutcome::Kind;
  if (!writes_run_files()) return {Kind::skipped, "plots: drawn by the process that writes the run's files"};
  std::string path = "tools/plot/" + script;
  if (!std::filesystem::exists(path)) path = std::string(SANDWALL_SOURCE_DIR) + "/tools/plot/" + script;
  if (!std::filesystem::exists(path)) return {Kind::skipped, "plots: skipped (tools/plot/" + script + " not found)"};
  const std::string python = python_with_matplotlib();
  if (python.empty())
    return {Kind::skipped, "plots: skipped — no Python with matplotlib found (install Debian's python3-matplotlib)"};
  std::vector<std::string> argv{python, path};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const ChildOutcome outcome = run_child(argv);
  if (outcome.succeeded()) return {Kind::drawn, "plots: written by tools/plot/" + script};
  if (!outcome.started) return {Kind::failed, "plots: " + python + " could not be started for tools/plot/" + script};
  return {Kind::failed, "plots: tools/plot/" + script + " failed: " + failure_reason(outcome)};
}

}  // namespace sandwall
