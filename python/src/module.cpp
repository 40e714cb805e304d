// The compiled part of the `sandwall` Python package; the package's __init__.py
// re-exports it with the pure-Python helpers (docs/python.md).
#include "bindings.hpp"
#include "sandwall/core/version.hpp"

PYBIND11_MODULE(_sandwall, m) {
  m.doc() = "sandwall: discrete element lab tests of sand against structures";
  m.attr("__version__") = sandwall::kVersion;
  m.attr("commit") = sandwall::kCommit;
  sandwall::python::bind_errors(m);
  sandwall::python::bind_world(m);
  sandwall::python::bind_servo(m);
  sandwall::python::bind_lab_tests(m);
  sandwall::python::bind_own_test(m);
}
