// Clean stops on SIGINT and SIGTERM: the handler only raises a flag; long loops poll
// it between steps, write a checkpoint where they can, and throw Interrupted, which
// the command line turns into a message and exit status 130.
#pragma once

#include <stdexcept>
#include <string>

namespace sandwall {

class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Installs the handlers (idempotent).
void install_interrupt_handlers();
// The signal received, or 0.
int interrupt_signal();

}  // namespace sandwall
