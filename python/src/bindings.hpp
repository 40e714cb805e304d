// The parts of the `sandwall` Python module (docs/python.md), one per file: the
// errors, the World and its walls, the servo, the lab tests and their run directories,
// a loading of one's own.
#pragma once

#include <pybind11/pybind11.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/io/config.hpp"

namespace sandwall {
class World;
}

namespace sandwall::python {

// Refuses `what` (an InputError naming it) while Python holds views of the World's
// sphere arrays (World.position and the others): it would move the memory they read.
void refuse_while_viewed(const World& world, const std::string& what);

// The index of a World's wall given by its name or index; InputError naming `what`
// for an unknown name or an index out of range.
std::size_t wall_index(const World& world, const pybind11::object& key, const char* what);

// Ctrl-C while stepping: a KeyboardInterrupt.
[[noreturn]] void raise_interrupt();

// A configuration from a file, or from TOML text, with "section.key=value"
// assignments over it (as `--set`), named in messages as arguments of `function`;
// `stress`: the preparation's stress set by the test's own key.
Config configuration(const std::optional<std::string>& path, const std::optional<std::string>& text,
                     const std::vector<std::string>& assignments, const std::string& function = "sandwall.run",
                     std::optional<double> stress = std::nullopt);

// progress=False: no progress lines and no stage lines on stdout for the call (the
// run's log.txt has them all).
class QuietLog {
 public:
  explicit QuietLog(bool progress);
  ~QuietLog();
  QuietLog(const QuietLog&) = delete;
  QuietLog& operator=(const QuietLog&) = delete;

 private:
  bool before_;
};

void bind_errors(pybind11::module_& m);
void bind_world(pybind11::module_& m);
void bind_servo(pybind11::module_& m);  // after bind_world: it adds to World
void bind_lab_tests(pybind11::module_& m);
void bind_own_test(pybind11::module_& m);  // after bind_lab_tests: it returns their tests

}  // namespace sandwall::python
