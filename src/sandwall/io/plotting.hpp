// Pictures at the end of a run: the plotting scripts (tools/plot/, matplotlib) are run
// with a Python interpreter that has matplotlib — Debian's /usr/bin/python3 first,
// then `python3` on PATH — as a child process given its arguments one by one
// (child_process.hpp: no shell sees a path). Without such a Python the run still
// succeeds and says so plainly; a script that fails says why (its last error line).
#pragma once

#include <string>
#include <vector>

namespace sandwall {

struct PlotOutcome {
  enum class Kind { drawn, skipped, failed };
  Kind kind = Kind::skipped;
  std::string line;  // for the log: what was drawn, why nothing was, or why it failed
  bool failed() const { return kind == Kind::failed; }
};

// Runs tools/plot/<script> with `arguments`, each passed to it as it is.
PlotOutcome run_plot_script(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace sandwall
