// sandwall's errors as Python exceptions, with the messages the command line prints:
// an input problem is a sandwall.InputError (a ValueError), a numerical failure a
// sandwall.NumericalError (a RuntimeError), a run stopped by Ctrl-C a
// KeyboardInterrupt (its checkpoint written where the run writes one).
#include "bindings.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/interrupt.hpp"

namespace py = pybind11;

namespace sandwall::python {

void bind_errors(py::module_& m) {
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });
}

}  // namespace sandwall::python
