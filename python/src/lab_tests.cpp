// The lab tests in Python: a configured test run, checked or resumed as the command
// line does it (same run directory, same messages), and a state of a finished run read
// back into a World (docs/python.md "Lab tests").
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/run_state.hpp"
#include "sandwall/scenarios/scenario.hpp"

namespace py = pybind11;

namespace sandwall::python {
namespace {

// A configuration from a file, or from TOML text, with "section.key=value"
// assignments over it (as `--set`).
Config configuration(const std::optional<std::string>& path, const std::optional<std::string>& text,
                     const std::vector<std::string>& assignments) {
  Config c = path ? Config::from_file(*path) : Config::from_string(text.value_or(""), "<python>");
  c.name_overrides("argument {} of sandwall.run");
  for (const auto& a : assignments) c.set(a);
  return c;
}

}  // namespace

void bind_lab_tests(py::module_& m) {
  m.def(
      "_run_configuration",
      [](const std::optional<std::string>& path, const std::optional<std::string>& text,
         const std::vector<std::string>& assignments, bool check_only, bool progress, bool plots, bool overwrite) {
        Config c = configuration(path, text, assignments);
        InterruptScope interrupts;
        py::gil_scoped_release release;
        return run_scenario(c, check_only, progress, plots, overwrite);
      },
      py::arg("path"), py::arg("text"), py::arg("assignments"), py::arg("check_only"), py::arg("progress"),
      py::arg("plots"), py::arg("overwrite"));
  m.def(
      "_resume",
      [](const std::string& run_dir, bool progress, bool plots, int threads, const std::vector<std::string>& set) {
        InterruptScope interrupts;
        py::gil_scoped_release release;
        return resume_scenario(run_dir, progress, plots, threads, set);
      },
      py::arg("run_dir"), py::arg("progress"), py::arg("plots"), py::arg("threads"), py::arg("set"));
  m.def(
      "_load_run_state",
      [](const std::string& run_dir, const std::string& label) {
        RunState s = load_run_state(run_dir, label);
        py::dict box;
        box["scenario"] = s.scenario;
        box["lower"] = std::array<double, 3>{s.lower.x, s.lower.y, s.lower.z};
        box["upper"] = std::array<double, 3>{s.upper.x, s.upper.y, s.upper.z};
        box["periodic"] = s.periodic;
        box["d50"] = s.d50;
        return py::make_tuple(std::make_unique<World>(std::move(s.world)), box);
      },
      py::arg("run_dir"), py::arg("label"));
}

}  // namespace sandwall::python
