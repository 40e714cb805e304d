// A loading of one's own from Python (docs/python.md "Your own test"): the C++
// OwnLoading — the test's preparation, series.csv by declared columns, checkpoints,
// the resume, the summary — under the package's OwnTest (own_test.py), which adds
// the loop over a programme and the conversions of its state.
#include <pybind11/stl.h>

#include <optional>
#include <tuple>

#include "bindings.hpp"
#include "lab_test_types.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/scenarios/own_loading.hpp"

namespace py = pybind11;

namespace sandwall::python {

void bind_own_test(py::module_& m) {
  py::class_<OwnLoading>(m, "_OwnLoading", "The C++ part of sandwall.OwnTest (own_test.py)")
      .def_property_readonly("name", &OwnLoading::name)
      .def_property_readonly("base_test", &OwnLoading::base_test)
      .def_property_readonly("run_directory", &OwnLoading::run_directory)
      .def_property_readonly("resumed", &OwnLoading::resumed)
      .def_property_readonly("records", &OwnLoading::records)
      .def_property_readonly("closed", &OwnLoading::closed)
      .def("close", &OwnLoading::close)
      .def_property_readonly("state_json", [](const OwnLoading& o) { return o.state().dump(); })
      .def_property_readonly("columns",
                             [](const OwnLoading& o) {
                               std::vector<std::tuple<std::string, std::string, std::string>> out;
                               for (const OwnColumn& c : o.columns()) out.emplace_back(c.name, c.unit, c.meaning);
                               return out;
                             })
      .def_property_readonly(
          "test", [](OwnLoading& o) -> LabTest& { return o.test(); }, py::return_value_policy::reference_internal)
      .def_property_readonly(
          "world", [](OwnLoading& o) -> World& { return o.world(); }, py::return_value_policy::reference_internal)
      .def("prepare",
           [](OwnLoading& o) {
             refuse_while_viewed(o.world(), "OwnTest.prepare");
             const QuietLog quiet(o.test().shows_progress());
             InterruptScope interrupts;
             py::gil_scoped_release release;
             o.prepare();
           })
      .def("record", &OwnLoading::record, py::arg("values"))
      .def(
          "checkpoint", [](OwnLoading& o, const std::string& state) { o.checkpoint(nlohmann::json::parse(state)); },
          py::arg("state_json"))
      .def(
          "finish",
          [](OwnLoading& o, const std::string& results) {
            const QuietLog quiet(o.test().shows_progress());
            o.finish(nlohmann::json::parse(results));
          },
          py::arg("results_json"))
      .def(
          "log",
          [](const OwnLoading& o, const std::string& line) {
            const QuietLog quiet(o.test().shows_progress());
            o.log(line);
          },
          py::arg("line"));
  m.def(
      "_open_own_test",
      [](const std::optional<std::string>& path, const std::vector<std::string>& assignments,
         std::optional<double> stress, const std::string& name,
         const std::vector<std::tuple<std::string, std::string, std::string>>& columns, bool progress, bool overwrite) {
        std::vector<OwnColumn> declared;
        for (const auto& [column, unit, meaning] : columns) declared.push_back({column, unit, meaning});
        const QuietLog quiet(progress);
        return std::make_unique<OwnLoading>(
            [&] { return configuration(path, std::nullopt, assignments, "sandwall.own_test", stress); }, name,
            std::move(declared), LabTestOptions{progress, false, false, overwrite});
      },
      py::arg("path"), py::arg("assignments"), py::arg("stress"), py::arg("name"), py::arg("columns"),
      py::arg("progress"), py::arg("overwrite"));
}

}  // namespace sandwall::python
