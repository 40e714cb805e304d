// Clean stops on SIGINT and SIGTERM: the handler only raises a flag; long loops poll
// it between steps, write a checkpoint where they can, and throw Interrupted, which
// the command line turns into a message and exit status 130.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace sandwall {

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the handlers (idempotent).
void install_interrupt_handlers();

// For a host program with signal handlers of its own (the Python module): while a
// scope lives, SIGINT and SIGTERM raise sandwall's flag, cleared when the scope opens
// and closes; the host's handlers return with it. Scopes do not nest.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct Saved;
  std::unique_ptr<Saved> saved_;  // the host's handlers
};
// The signal received, or 0.
int interrupt_signal();

}  // namespace sandwall
