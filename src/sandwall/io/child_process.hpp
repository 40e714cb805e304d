// Helper programs (the plotting scripts) run as a child process from an argument
// vector — posix_spawn, never a shell — so a path or a user's string reaches the
// program as one argument, whatever characters it holds.
#pragma once

#include <string>
#include <vector>

namespace sandwall {

struct ChildOutcome {
  bool started = false;    // the program could be started at all
  int status = -1;         // its exit status; -1 when killed by a signal or not started
  std::string error_tail;  // the last lines it wrote to stderr (for the message of a failure)
  bool succeeded() const { return started && status == 0; }
};

// Runs argv[0] (looked up on PATH when it has no '/') with argv; stdin is /dev/null,
// stdout is discarded, stderr is kept (its last `tail_bytes`) for the message.
ChildOutcome run_child(const std::vector<std::string>& argv, std::size_t tail_bytes = 2000);

}  // namespace sandwall
