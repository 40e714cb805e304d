// Pictures at the end of a run: the plotting scripts (tools/plot/, matplotlib) are run
// with a Python interpreter that has matplotlib — Debian's /usr/bin/python3 first,
// then `python3` on PATH. Without one the run still succeeds and says so plainly.
#pragma once

#include <string>

namespace sandwall {

// Runs tools/plot/<script> with `arguments`; returns a line for the log.
std::string run_plot_script(const std::string& script, const std::string& arguments);

}  // namespace sandwall
