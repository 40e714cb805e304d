#include "sandwall/io/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include "sandwall/io/output_rank.hpp"

namespace sandwall {

Progress::Progress(bool enabled, double interval_s)
    : enabled_(enabled && writes_run_files()),
      terminal_(isatty(fileno(stdout)) != 0),
      interval_(terminal_ ? 1.0 : interval_s) {}

void Progress::operator()(const std::string& stage, const std::string& text) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_ && stage == stage_) return;
  last_ = now;
  stage_ = stage;
  std::printf(terminal_ ? "\r%-24s %s\x1b[K" : "%-24s %s\n", stage.c_str(), text.c_str());
  std::fflush(stdout);
}

void Progress::end_line() {
  if (enabled_ && terminal_) std::printf("\n");
}

}  // namespace sandwall
