// The lab tests in Python: a configured test run, checked or resumed as the command
// line does it (same run directory, same messages), or opened and run stage by stage
// with its specimen's World in reach between the stages; and a state of a finished run
// read back into a World (docs/python.md "Lab tests", "Stage by stage").
#include <fmt/core.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "lab_test_types.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/lab_test_registry.hpp"
#include "sandwall/scenarios/oedometer.hpp"
#include "sandwall/scenarios/run_state.hpp"
#include "sandwall/scenarios/scenario.hpp"
#include "sandwall/scenarios/triaxial.hpp"
#include "sandwall/scenarios/wall_shear.hpp"

namespace py = pybind11;

namespace sandwall::python {

Config configuration(const std::optional<std::string>& path, const std::optional<std::string>& text,
                     const std::vector<std::string>& assignments, const std::string& function,
                     std::optional<double> stress) {
  Config c = path ? Config::from_file(*path) : Config::from_string(text.value_or(""), "<python>");
  c.name_overrides("argument {} of " + function);
  for (const auto& a : assignments) c.set(a);
  // The preparation's stress by the key of the test's own (triaxial.confining_stress,
  // shear.normal_stress, oedometer.initial_stress).
  if (stress) c.set(fmt::format("{}={:.17g}", find_lab_test(c).preparation_stress_key, *stress));
  return c;
}

QuietLog::QuietLog(bool progress) : before_(set_log_echo(progress)) {}
QuietLog::~QuietLog() { set_log_echo(before_); }

namespace {

// One of the box's walls by its name (the World's own: "x-" … "z+" in the cube, "y-"
// and "y+" in a periodic cell) or its index in that order.
std::size_t box_wall_index(const World& world, const py::object& wall) {
  std::string names;
  for (const Wall& w : world.walls) names += (names.empty() ? "" : ", ") + w.name;
  if (py::isinstance<py::str>(wall)) {
    const std::string name = wall.cast<std::string>();
    for (std::size_t i = 0; i < world.walls.size(); ++i)
      if (world.walls[i].name == name) return i;
    throw InputError("wall_stress: no wall of the box named '" + name + "' (its walls: " + names + ")");
  }
  if (py::isinstance<py::int_>(wall)) {
    const auto i = wall.cast<long long>();
    if (i >= 0 && static_cast<std::size_t>(i) < world.walls.size()) return static_cast<std::size_t>(i);
  }
  throw InputError("wall_stress: give the name of one of the box's walls: " + names);
}

// A test in a box (the triaxial cell, the oedometer's box or periodic cell): its
// walls' stresses, its size and void ratio between stages, through `box(test)`.
template <class Test, class Box>
void bind_box_test(py::module_& m, const char* name, const char* doc, Box box) {
  py::class_<Test, LabTest>(m, name, doc)
      .def(
          "wall_stress",
          [box](Test& t, const py::object& wall) { return box(t).wall_stress(box_wall_index(t.world(), wall)); },
          py::arg("wall"),
          "The normal stress on one of the box's walls, Pa, compression positive.\n\n"
          "wall: its name, 'x-', 'x+', 'y-', 'y+', 'z-' or 'z+' (a periodic cell's: 'y-', 'y+'); its index in that "
          "order is accepted too.\nRaises InputError for another name or index.")
      .def_property_readonly(
          "size",
          [box](Test& t) {
            const Vec3 s = box(t).size();
            return std::array<double, 3>{s.x, s.y, s.z};
          },
          "(3,) m, the box's edges between its walls (a periodic cell: its periods along x and z)")
      .def_property_readonly(
          "void_ratio", [box](Test& t) { return box(t).void_ratio(); },
          "-, of the whole box (the grains' volume, overlaps counted once a sphere)");
}

}  // namespace

void bind_lab_tests(py::module_& m) {
  m.def(
      "_run_configuration",
      [](const std::optional<std::string>& path, const std::optional<std::string>& text,
         const std::vector<std::string>& assignments, bool check_only, bool progress, bool plots, bool overwrite) {
        Config c = configuration(path, text, assignments, check_only ? "sandwall.check" : "sandwall.run");
        const QuietLog quiet(progress);
        InterruptScope interrupts;
        py::gil_scoped_release release;
        return run_scenario(c, check_only, progress, plots, overwrite);
      },
      py::arg("path"), py::arg("text"), py::arg("assignments"), py::arg("check_only"), py::arg("progress"),
      py::arg("plots"), py::arg("overwrite"));
  m.def(
      "_resume",
      [](const std::string& run_dir, bool progress, bool plots, int threads, const std::vector<std::string>& set) {
        const QuietLog quiet(progress);
        InterruptScope interrupts;
        py::gil_scoped_release release;
        return resume_scenario(run_dir, progress, plots, threads, set);
      },
      py::arg("run_dir"), py::arg("progress"), py::arg("plots"), py::arg("threads"), py::arg("set"));
  py::class_<LabTest> lab_test(m, "LabTest",
                               "A configured lab test as its stages: place, compact, consolidate, shear, summarise "
                               "(docs/python.md \"Stage by stage\")");
  lab_test.def_property_readonly("next_stage", &LabTest::next_stage, "str, the next stage due, or '' when finished")
      .def_property_readonly("run_directory", &LabTest::run_directory, "str, where the test writes its files")
      .def_property_readonly(
          "world", [](LabTest& t) -> World& { return t.world(); }, py::return_value_policy::reference_internal,
          "the specimen's World, the same object through all stages")
      .def(
          "run_stage",
          [](LabTest& t, const std::string& stage) {
            if (stage != "summarise") refuse_while_viewed(t.world(), "LabTest.run_stage('" + stage + "')");
            const QuietLog quiet(t.shows_progress());
            InterruptScope interrupts;
            py::gil_scoped_release release;
            t.run_stage(stage);
          },
          py::arg("stage"),
          "Runs the stage named, which must be the next one due (LabTest.stages lists them in order).\n"
          "Raises InputError for another stage or while a view of the World's sphere arrays is held; "
          "NumericalError and KeyboardInterrupt as a run.")
      .def(
          "run",
          [](LabTest& t) {
            refuse_while_viewed(t.world(), "LabTest.run");
            const QuietLog quiet(t.shows_progress());
            InterruptScope interrupts;
            py::gil_scoped_release release;
            return t.run();
          },
          "Runs every stage still due and returns the run directory (str). Raises as run_stage.");
  // The stages in order, a class attribute (a list of str).
  lab_test.attr("stages") = std::vector<std::string>(kLabStages.begin(), kLabStages.end());
  static std::vector<std::string> stage_docs;  // pybind11 keeps the pointer, so they live as long as the module
  for (const char* stage : kLabStages)
    stage_docs.push_back(std::string("runs the stage '") + stage + "' (it must be the next one due)");
  for (std::size_t i = 0; i < kLabStages.size(); ++i)
    lab_test.def(
        kLabStages[i],
        [name = std::string(kLabStages[i])](LabTest& t) {
          if (name != "summarise") refuse_while_viewed(t.world(), "LabTest." + name);
          const QuietLog quiet(t.shows_progress());
          InterruptScope interrupts;
          py::gil_scoped_release release;
          t.run_stage(name);
        },
        stage_docs[i].c_str());
  bind_box_test<TriaxialTest>(m, "TriaxialTest",
                              "The triaxial test, stage by stage; its cube's walls by name: x-, x+, y-, y+ (axial), "
                              "z-, z+",
                              [](TriaxialTest& t) -> const CubeSpecimen& { return t.specimen(); });
  bind_box_test<OedometerTest>(m, "OedometerTest",
                               "The oedometer test, stage by stage; its cube's walls by name: x-, x+, y-, y+ (the "
                               "loading wall), z-, z+; with oedometer.lateral = 'periodic' only y-, y+",
                               [](OedometerTest& t) -> const OedometerTest& { return t; });
  py::class_<WallShearTest, LabTest>(
      m, "WallShearTest",
      "The wall shear test, stage by stage (docs/python.md \"Stage by stage\"). Its World's walls by name: "
      "'bottom' (the grooved wall), 'left', 'right', 'top' (with box.top_segments: "
      "'top', 'top_2', ...)")
      .def_property_readonly(
          "shear_displacement", [](WallShearTest& t) { return t.box().shear_displacement(); }, "m, u_x of the box")
      .def_property_readonly(
          "normal_force", [](WallShearTest& t) { return t.box().normal_force(); }, "N, of the sand on the top wall")
      .def_property_readonly(
          "shear_force", [](WallShearTest& t) { return t.box().shear_force(); },
          "N, of the sand against the box (top and side walls)")
      .def_property_readonly(
          "height", [](WallShearTest& t) { return t.box().height(); }, "m, of the top wall above the valley floor")
      .def_property_readonly(
          "area", [](WallShearTest& t) { return t.box().area(); }, "m², of the top wall")
      .def_property_readonly(
          "void_ratio", [](WallShearTest& t) { return t.box().void_ratio(); },
          "-, of the box from the valley floor to the top wall")
      .def_property_readonly(
          "d50", [](WallShearTest& t) { return t.box().geometry.d50; }, "m, the grains' median diameter")
      .def(
          "open_gap", [](WallShearTest& t) { t.box().open_gap(); },
          "raises the side walls to the gap above the peaks (the shear stage does it first)")
      .def(
          "remove_leaked",
          [](WallShearTest& t) {
            refuse_while_viewed(t.world(), "WallShearTest.remove_leaked");
            return t.box().remove_leaked();
          },
          "Removes the grains wholly outside the box (leaked through the gap); returns how many. Raises "
          "InputError while a view of the World's sphere arrays is held.");
  m.def(
      "_open_lab_test",
      [](const std::optional<std::string>& path, const std::vector<std::string>& assignments, bool progress, bool plots,
         bool overwrite, std::optional<double> stress, const std::string& function) {
        Config c = configuration(path, std::nullopt, assignments, function, stress);
        const QuietLog quiet(progress);
        return open_lab_test(c, {progress, plots, false, overwrite});
      },
      py::arg("path"), py::arg("assignments"), py::arg("progress"), py::arg("plots"), py::arg("overwrite"),
      py::arg("stress") = py::none(), py::arg("function") = "sandwall.lab_test");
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
