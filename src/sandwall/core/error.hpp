// Errors a user can act on. Every input problem is reported as an InputError that
// names where it came from (file and line, or configuration key) and what is allowed;
// the command line prints it and exits with a non-zero status, never a crash
// (docs/configuration.md "Exit statuses").
#pragma once

#include <stdexcept>
#include <string>

namespace sandwall {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "<file>:<line>: <what>" — the form compilers use, so editors can jump to it.
inline InputError input_error_at(const std::string& file, long line, const std::string& what) {
  return InputError(file + ":" + std::to_string(line) + ": " + what);
}

// A file of the run could not be written or read back by the operating system (disk
// full, not writable, vanished): the input was fine, the machine was not. It is an
// InputError for every caller that only reports it; the command line gives it its own
// exit status (4).
class IoError : public InputError {
 public:
  using InputError::InputError;
};

// A helper program the command runs (a plotting script) failed; the message is its
// own last error line. Exit status 5.
class HelperError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Raised when the numerical state becomes unusable (NaN, runaway overlap).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sandwall
