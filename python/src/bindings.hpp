// The parts of the `sandwall` Python module (docs/python.md), one per file: the
// errors, the World and its walls, the lab tests and their run directories.
#pragma once

#include <pybind11/pybind11.h>

namespace sandwall::python {

void bind_errors(pybind11::module_& m);
void bind_world(pybind11::module_& m);
void bind_lab_tests(pybind11::module_& m);

}  // namespace sandwall::python
