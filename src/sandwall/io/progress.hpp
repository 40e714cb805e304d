// Progress: the one-line report of a long stage (stage, strain or displacement,
// stresses, speed, ETA), rewritten in place on a terminal and written once per
// interval into a log.
#pragma once

#include <chrono>
#include <string>

namespace sandwall {

// s of wall time since `start` (a stage's cost, for logs and summaries).
inline double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class Progress {
 public:
  Progress(bool enabled, double interval_s);
  // Prints when the interval has passed or the stage changed.
  void operator()(const std::string& stage, const std::string& text);
  // Ends an in-place line on a terminal.
  void end_line();

 private:
  bool enabled_, terminal_;
  double interval_;
  std::chrono::steady_clock::time_point last_{};
  std::string stage_;
};

}  // namespace sandwall
