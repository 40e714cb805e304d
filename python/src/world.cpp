// The World in Python: materials, spheres, walls and stepping, with the sphere arrays
// as numpy views of the World's own memory (docs/python.md "The World").
//
// A view is valid while the number and order of the spheres stay as they are: adding
// or removing spheres, sorting them, loading a state or running a lab-test stage
// moves the arrays, so each of these is refused while a view is held (del it, or keep
// a .copy()); take a fresh view after (each property access makes one; it is cheap). Walls are reached through handles
// that look their wall up on every access, so they stay valid as walls are added.
#include "sandwall/world/world.hpp"

#include <fmt/core.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <utility>

#include "bindings.hpp"
#include "sandwall/analysis/balance.hpp"
#include "sandwall/analysis/cell_average.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/walls/saw_tooth.hpp"
#include "sandwall/walls/stl_reader.hpp"

namespace py = pybind11;

namespace sandwall::python {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 array is an (N, 3) array of doubles");

// A friction angle set from Python, in radians: one of 90° or more is no friction
// angle (tan ≥ ∞), and most likely degrees.
double friction_in_radians(double radians, const char* what) {
  if (radians >= 0.0 && radians < std::numbers::pi / 2) return radians;
  throw InputError(
      fmt::format("{} = {:g}: a friction angle in radians, from 0 to below π/2 (for degrees: "
                  "math.radians({:g}))",
                  what, radians, radians));
}

Vec3 to_vec3(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
std::array<double, 3> to_array(const Vec3& v) { return {v.x, v.y, v.z}; }

// What every view of a World's sphere arrays hangs on (its numpy base): the World,
// kept alive, and the array's name. A view's slices hang on the view, so the keeper
// lives exactly as long as some array reads the World's memory.
struct ViewKeeper {
  py::object world;
  std::string name;
};

// The keepers of each World's views, as weak references (dead ones pruned on use).
// Never destroyed: its references must not be released after the interpreter is.
std::unordered_map<const World*, std::vector<py::weakref>>& live_views() {
  static auto* views = new std::unordered_map<const World*, std::vector<py::weakref>>;
  return *views;
}

py::object keeper_for(const py::object& owner, const char* name) {
  py::object keeper = py::cast(ViewKeeper{owner, name});
  std::vector<py::weakref>& views = live_views()[&owner.cast<const World&>()];
  std::erase_if(views, [](const py::weakref& ref) { return ref().is_none(); });
  views.emplace_back(keeper);
  return keeper;
}

// An (N, 3) float64 view of a column of Vec3 of the World `owner`.
py::array vec3_view(std::vector<Vec3>& column, const py::object& owner, const char* name, bool writeable) {
  static double none[3];
  void* data = column.empty() ? static_cast<void*>(none) : static_cast<void*>(column.data());
  py::array a(py::dtype::of<double>(), {static_cast<py::ssize_t>(column.size()), py::ssize_t{3}},
              {static_cast<py::ssize_t>(sizeof(Vec3)), static_cast<py::ssize_t>(sizeof(double))}, data,
              keeper_for(owner, name));
  if (!writeable) a.attr("flags").attr("writeable") = false;
  return a;
}

template <class T>
py::array column_view(std::vector<T>& column, const py::object& owner, const char* name) {
  static T none[1];
  void* data = column.empty() ? static_cast<void*>(none) : static_cast<void*>(column.data());
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(column.size())}, {static_cast<py::ssize_t>(sizeof(T))},
              data, keeper_for(owner, name));
  a.attr("flags").attr("writeable") = false;  // derived quantities: set through methods
  return a;
}

// A wall of a World, by index: valid however many walls are added after it.
struct WallHandle {
  World* world;
  std::size_t index;
  py::object owner;  // keeps the World alive
  Wall& wall() const { return world->walls.at(index); }
};

// `f(plane)` of a plane wall, None (nullopt) for a mesh wall.
template <class F>
auto of_plane(const WallHandle& h, F f) -> std::optional<decltype(f(std::declval<const PlaneShape&>()))> {
  const auto* plane = std::get_if<PlaneShape>(&h.wall().shape);
  if (!plane) return std::nullopt;
  return f(*plane);
}

// A Python callable as a World controller (stage 4 of a step): it runs with the GIL,
// which the stepping released.
std::function<void(World&)> python_controller(py::function f) {
  auto held = std::make_shared<py::function>(std::move(f));
  return [held](World& w) {
    py::gil_scoped_acquire gil;
    (*held)(py::cast(&w, py::return_value_policy::reference));
  };
}

// Steps the World `steps` times with the GIL released, calling `callback(world)`
// every `every` steps (a callback that returns False ends the run there). Ctrl-C ends
// it between two steps as a KeyboardInterrupt.
std::uint64_t run_world(World& w, std::uint64_t steps, const py::object& callback, std::uint64_t every) {
  if (!callback.is_none() && every == 0) throw InputError("World.run: `every` must be at least 1 with a callback");
  const std::uint64_t chunk = callback.is_none() ? steps : every;
  InterruptScope interrupts;
  std::uint64_t done = 0;
  while (done < steps) {
    const std::uint64_t n = std::min(chunk, steps - done);
    bool interrupted = false;
    {
      py::gil_scoped_release release;
      for (std::uint64_t k = 0; k < n; ++k) {
        w.step();
        ++done;
        if (interrupt_signal() != 0) {
          interrupted = true;
          break;
        }
      }
    }
    if (interrupted) raise_interrupt();
    if (!callback.is_none()) {
      const py::object go_on = callback(py::cast(&w, py::return_value_policy::reference));
      if (!go_on.is_none() && !go_on.cast<bool>()) break;
    }
  }
  return done;
}

py::dict contacts_of(const World& w) {
  const PairTable& t = w.pairs;
  std::vector<std::size_t> rows;
  for (std::size_t p = 0; p < t.first.size(); ++p)
    if (t.touching[p]) rows.push_back(p);
  const auto n = static_cast<py::ssize_t>(rows.size());
  py::array_t<std::uint32_t> first(n), second(n);
  py::array_t<double> force({n, py::ssize_t{3}}), branch({n, py::ssize_t{3}});
  auto f1 = first.mutable_unchecked<1>();
  auto f2 = second.mutable_unchecked<1>();
  auto fo = force.mutable_unchecked<2>();
  auto br = branch.mutable_unchecked<2>();
  for (py::ssize_t k = 0; k < n; ++k) {
    const std::size_t p = rows[static_cast<std::size_t>(k)];
    f1(k) = t.first[p];
    f2(k) = t.second[p];
    // From A's centre to B's image in reach: the branch vector of the contact.
    const Vec3 d = w.particles.position[t.second[p]] + t.shift(p) - w.particles.position[t.first[p]];
    for (int a = 0; a < 3; ++a) {
      fo(k, a) = t.force_on_second[p][a];
      br(k, a) = d[a];
    }
  }
  py::dict out;
  out["first"] = first;
  out["second"] = second;
  out["force_on_second"] = force;
  out["branch"] = branch;
  return out;
}

py::array_t<double> to_matrix(const Tensor3& t) {
  py::array_t<double> out({py::ssize_t{3}, py::ssize_t{3}});
  auto o = out.mutable_unchecked<2>();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) o(i, j) = t[i][j];
  return out;
}

// The averages over a cell (analysis/cell_average.hpp) as a dict of numbers and arrays.
py::dict cell_average_of(const World& w, const std::array<double, 3>& lower, const std::array<double, 3>& upper) {
  for (int a = 0; a < 3; ++a)
    if (!(lower[a] < upper[a])) throw InputError("cell_average: the cell's lower corner must lie below its upper one");
  const CellAverage c = average_cell(w, to_vec3(lower), to_vec3(upper));
  py::dict out;
  out["spheres"] = c.spheres;
  out["volume"] = c.volume;
  out["solid_volume"] = c.solid_volume;
  out["void_ratio"] = c.void_ratio;
  out["displacement"] = to_array(c.displacement);
  out["rotation"] = to_array(c.rotation);
  out["stress"] = to_matrix(c.stress);
  out["couple_stress"] = to_matrix(c.couple_stress);
  return out;
}

}  // namespace

[[noreturn]] void raise_interrupt() {
  PyErr_SetString(PyExc_KeyboardInterrupt, "interrupted while stepping");
  throw py::error_already_set();
}

std::size_t wall_index(const World& w, const py::object& key, const char* what) {
  if (py::isinstance<py::str>(key)) {
    const std::string name = key.cast<std::string>();
    for (std::size_t i = 0; i < w.walls.size(); ++i)
      if (w.walls[i].name == name) return i;
    throw InputError(fmt::format("{}: no wall named '{}'", what, name));
  }
  const std::string indices =
      w.walls.empty() ? std::string("it has no walls") : fmt::format("indices 0 to {}", w.walls.size() - 1);
  if (!py::isinstance<py::int_>(key))
    throw InputError(fmt::format("{}: give a wall's name or its index ({}), not a {}", what, indices,
                                 std::string(py::str(key.get_type().attr("__name__")))));
  const auto i = key.cast<long long>();
  if (i < 0 || static_cast<std::size_t>(i) >= w.walls.size())
    throw InputError(fmt::format("{}: no wall {} ({})", what, i, indices));
  return static_cast<std::size_t>(i);
}

void refuse_while_viewed(const World& world, const std::string& what) {
  auto found = live_views().find(&world);
  if (found == live_views().end()) return;
  std::vector<py::weakref>& views = found->second;
  std::vector<std::string> held;
  std::erase_if(views, [&](const py::weakref& ref) {
    const py::object keeper = ref();
    if (keeper.is_none()) return true;
    held.push_back(keeper.cast<const ViewKeeper&>().name);
    return false;
  });
  if (views.empty()) live_views().erase(found);
  if (held.empty()) return;
  std::sort(held.begin(), held.end());
  held.erase(std::unique(held.begin(), held.end()), held.end());
  std::string names;
  for (const std::string& n : held) names += (names.empty() ? "" : ", ") + n;
  throw InputError(what + ": views of the World's sphere arrays (" + names +
                   ") are still held, and this moves the arrays they read; delete them (del) or keep copies "
                   "(.copy()) first, and take fresh views after");
}

void bind_world(py::module_& m) {
  py::enum_<NormalModel>(m, "NormalModel")
      .value("linear", NormalModel::linear)
      .value("hertz_mindlin", NormalModel::hertz_mindlin);
  py::enum_<RollingLimitRadius>(m, "RollingLimitRadius")
      .value("mean", RollingLimitRadius::mean)
      .value("min", RollingLimitRadius::min);

  py::class_<Material>(m, "Material", "A grain material (SI units, angles in radians; the defaults are Table 1's)")
      .def(py::init<>())
      .def_readwrite("name", &Material::name, "str, a label for messages")
      .def_readwrite("density", &Material::density, "kg/m³")
      .def_readwrite("contact_modulus", &Material::contact_modulus, "Pa, E_c")
      .def_readwrite("stiffness_ratio", &Material::stiffness_ratio, "-, ν_c = K_s/K_n")
      .def_property(
          "friction_angle", [](const Material& m) { return m.friction_angle; },
          [](Material& m, double radians) {
            m.friction_angle = friction_in_radians(radians, "Material.friction_angle");
          },
          "rad, μ, in [0, π/2)")
      .def_readwrite("rolling", &Material::rolling, "bool: contact moments against rolling (eqs. 5–6)")
      .def_readwrite("rolling_stiffness", &Material::rolling_stiffness, "-, β")
      .def_readwrite("rolling_limit", &Material::rolling_limit, "-, η")
      .def_readwrite("rolling_limit_radius", &Material::rolling_limit_radius,
                     "the lever of η: RollingLimitRadius.mean, (R_A+R_B)/2, or .min, min(R_A, R_B)")
      .def_readwrite("twisting", &Material::twisting, "bool: contact moments against twisting")
      .def_readwrite("twisting_stiffness", &Material::twisting_stiffness, "-, β_tw")
      .def_readwrite("twisting_limit", &Material::twisting_limit, "-, η_tw")
      .def_readwrite("normal_model", &Material::normal_model,
                     "NormalModel.linear (Table 1's law) or NormalModel.hertz_mindlin");

  py::class_<WallSurface>(m, "WallSurface", "A wall's contact surface (angles in radians)")
      .def(py::init<>())
      .def_property(
          "friction_angle", [](const WallSurface& w) { return w.friction_angle; },
          [](WallSurface& w, double radians) {
            w.friction_angle = friction_in_radians(radians, "WallSurface.friction_angle");
          },
          "rad, μ_w, in [0, π/2)")
      .def_readwrite("rolling", &WallSurface::rolling, "bool: rolling resistance at the wall's contacts")
      .def_readwrite("radius_ratio", &WallSurface::radius_ratio,
                     "-, k: the wall acts as a sphere of radius k·R (k = 2: K_n = 4/3·E_c·R; docs/physics.md)")
      .def_readwrite("infinite_radius", &WallSurface::infinite_radius, "a flat half-space (k = ∞)");

  py::class_<Wall>(m, "Wall", "A rigid wall, not yet in a World (add it with World.add_wall)")
      .def_readwrite("name", &Wall::name, "str: the name World.wall(name) finds it by")
      .def_readwrite("surface", &Wall::surface, "WallSurface: its friction and contact stiffness")
      .def_property(
          "velocity", [](const Wall& w) { return to_array(w.velocity); },
          [](Wall& w, const std::array<double, 3>& v) { w.velocity = to_vec3(v); }, "m/s");
  m.def(
      "plane_wall",
      [](std::string name, const std::array<double, 3>& point, const std::array<double, 3>& normal,
         const WallSurface& surface) {
        const Vec3 n = to_vec3(normal);
        if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)) || (n.x == 0 && n.y == 0 && n.z == 0))
          throw InputError("plane_wall '" + name + "': the normal must be a finite, nonzero vector");
        return make_plane_wall(std::move(name), to_vec3(point), n, surface);
      },
      py::arg("name"), py::arg("point"), py::arg("normal"), py::arg("surface") = WallSurface{},
      "An infinite plane wall, to add with World.add_wall.\n\n"
      "name: str; point: (3,) m, a point of the plane; normal: (3,), towards the spheres (normalised here);\n"
      "surface: WallSurface. Returns a Wall. Raises InputError for a zero normal.");
  m.def(
      "mesh_wall",
      [](std::string name, py::array_t<double, py::array::c_style | py::array::forcecast> corners,
         const WallSurface& surface) {
        if (corners.ndim() != 3 || corners.shape(1) != 3 || corners.shape(2) != 3)
          throw InputError("mesh_wall '" + name + "': corners must be an array of shape (T, 3, 3), m");
        auto c = corners.unchecked<3>();
        std::vector<std::array<Vec3, 3>> triangles(static_cast<std::size_t>(c.shape(0)));
        for (py::ssize_t t = 0; t < c.shape(0); ++t)
          for (py::ssize_t k = 0; k < 3; ++k) triangles[t][k] = {c(t, k, 0), c(t, k, 1), c(t, k, 2)};
        return make_mesh_wall(name, TriMesh::from_triangles(triangles, name), surface);
      },
      py::arg("name"), py::arg("corners"), py::arg("surface") = WallSurface{},
      "A triangle mesh wall from corner coordinates.\n\n"
      "name: str; corners: array (T, 3, 3), m, each triangle counter-clockwise seen from the spheres;\n"
      "surface: WallSurface. Returns a Wall. Raises InputError for a wrong shape or a degenerate triangle.");
  m.def(
      "stl_wall",
      [](std::string name, const std::string& path, double scale, const WallSurface& surface) {
        return make_mesh_wall(std::move(name), read_stl(path, scale), surface);
      },
      py::arg("name"), py::arg("path"), py::arg("scale") = 1.0, py::arg("surface") = WallSurface{},
      "A mesh wall from an STL file.\n\n"
      "name: str; path: an ASCII or binary STL file; scale: its coordinates times scale are m;\n"
      "surface: WallSurface. Returns a Wall. Raises InputError for an unreadable or malformed file.");
  m.def(
      "saw_tooth_wall",
      [](std::string name, double height, double spacing, double inclination, double length, double width,
         double x_start, double overhang, const WallSurface& surface) {
        SawToothProfile p;
        p.height = height;
        p.spacing = spacing;
        p.inclination = inclination;
        return make_mesh_wall(name, make_saw_tooth_mesh(p, x_start, length, width, overhang, name), surface);
      },
      py::arg("name"), py::arg("height"), py::arg("spacing"), py::arg("inclination"), py::arg("length"),
      py::arg("width"), py::arg("x_start") = 0.0, py::arg("overhang") = 0.0, py::arg("surface") = WallSurface{},
      "The paper's saw-tooth wall (docs/engine.md \"Saw-tooth walls\").\n\n"
      "height: h_g, m; spacing: s_g, m; inclination: α_g, rad; length: along x, m; width: along z, m;\n"
      "x_start: m, where the teeth begin; overhang: m past each z end; surface: WallSurface.\n"
      "Teeth along x, grooves along z, valley floor at y = 0. Returns a Wall. Raises InputError for a\n"
      "profile that cannot be a wall.");

  m.def(
      "profile_wall",
      [](std::string name, const py::array_t<double, py::array::c_style | py::array::forcecast>& points, double width,
         double overhang, const WallSurface& surface) {
        if (points.ndim() != 2 || points.shape(1) != 2)
          throw InputError(name + ": a profile is an array of points (x, height), shape (N, 2)");
        std::vector<WallPoint> line(static_cast<std::size_t>(points.shape(0)));
        for (std::size_t i = 0; i < line.size(); ++i)
          line[i] = {points.at(static_cast<py::ssize_t>(i), 0), points.at(static_cast<py::ssize_t>(i), 1)};
        const WallProfile profile = WallProfile::from_points(std::move(line), false, name);
        return make_mesh_wall(name,
                              profile.over(profile.points().front().x, profile.points().back().x, name)
                                  .mesh(-overhang, width + overhang, name),
                              surface);
      },
      py::arg("name"), py::arg("points"), py::arg("width"), py::arg("overhang") = 0.0,
      py::arg("surface") = WallSurface{},
      "A wall of a measured profile (docs/engine.md \"Wall profiles\").\n\n"
      "points: array (N, 2) of (x, height), m, x strictly increasing, straight between them; width: m along z;\n"
      "overhang: m past each z end; surface: WallSurface. Its lowest point at y = 0. Returns a Wall.\n"
      "Raises InputError for gaps, x not increasing, or fewer than two points.");

  py::class_<ViewKeeper>(m, "_ViewKeeper", "what a view of a World's sphere arrays hangs on");

  py::class_<WallHandle>(m, "WallHandle",
                         "A wall in a World (World.wall(name)): its motion and the resultants of the last step.\n"
                         "Valid however many walls are added after it. Vectors are (x, y, z) in world axes.")
      .def_property_readonly(
          "name", [](const WallHandle& h) { return h.wall().name; }, "str")
      .def_property_readonly(
          "index", [](const WallHandle& h) { return h.index; }, "int, its place in the World's walls")
      .def_property(
          "velocity", [](const WallHandle& h) { return to_array(h.wall().velocity); },
          [](WallHandle& h, const std::array<double, 3>& v) { h.wall().velocity = to_vec3(v); }, "m/s")
      .def_property(
          "translation", [](const WallHandle& h) { return to_array(h.wall().translation); },
          [](WallHandle& h, const std::array<double, 3>& v) {
            h.wall().translation = to_vec3(v);
            h.world->invalidate_neighbors();
          },
          "m, from the wall's own frame to where it stands")
      .def_property_readonly(
          "point",
          [](const WallHandle& h) {
            return of_plane(h, [&](const PlaneShape& p) { return to_array(p.point + h.wall().translation); });
          },
          "m, a point of a plane wall where it stands now (None for a mesh wall)")
      .def_property_readonly(
          "normal",
          [](const WallHandle& h) { return of_plane(h, [](const PlaneShape& p) { return to_array(p.normal); }); },
          "unit, a plane wall's normal, into the sand (None for a mesh wall); the sand's normal force on it is "
          "−force·normal, compression positive (normal_force)")
      .def_property_readonly(
          "normal_force",
          [](const WallHandle& h) {
            return of_plane(h, [&](const PlaneShape& p) { return -dot(h.wall().force, p.normal); });
          },
          "N, the sand's force on a plane wall along its normal, compression positive: the wall's stress is "
          "this over the area the container loads (None for a mesh wall)")
      .def_property_readonly(
          "force", [](const WallHandle& h) { return to_array(h.wall().force); }, "N, of the spheres on the wall")
      .def_property_readonly(
          "moment", [](const WallHandle& h) { return to_array(h.wall().moment); },
          "N·m, about moment_reference + translation")
      .def_property(
          "moment_reference", [](const WallHandle& h) { return to_array(h.wall().moment_reference); },
          [](WallHandle& h, const std::array<double, 3>& v) { h.wall().moment_reference = to_vec3(v); }, "m")
      .def_property_readonly(
          "stiffness", [](const WallHandle& h) { return h.wall().stiffness; }, "N/m, Σ K_n of its contacts")
      .def_property_readonly(
          "contact_count", [](const WallHandle& h) { return h.wall().contact_count; }, "spheres touching it");

  py::class_<WorldSettings>(m, "WorldSettings", "How a World steps (World.settings; SI units)")
      .def_property(
          "gravity", [](const WorldSettings& s) { return to_array(s.gravity); },
          [](WorldSettings& s, const std::array<double, 3>& g) { s.gravity = to_vec3(g); }, "m/s²")
      .def_readwrite("local_damping", &WorldSettings::local_damping, "-, α_d")
      .def_readwrite("time_step", &WorldSettings::time_step, "s; 0: automatic")
      .def_readwrite("time_step_safety", &WorldSettings::time_step_safety, "-, of the critical step")
      .def_readwrite("time_step_interval", &WorldSettings::time_step_interval, "steps between estimates")
      .def_readwrite("skin", &WorldSettings::skin, "m; 0: 0.1 × the mean radius")
      .def_readwrite("threads", &WorldSettings::threads, "0: OpenMP's default")
      .def_readwrite("max_overlap_fraction", &WorldSettings::max_overlap_fraction,
                     "-, the blow-up guard: an overlap beyond this fraction of the smaller radius stops the run")
      .def_readwrite("planar", &WorldSettings::planar,
                     "plane motion: the spheres move in the x–y plane and turn about z only (a 2D run)")
      .def_property(
          "morton_cells",
          [](const WorldSettings& s) {
            return std::string(s.morton_cells == MortonCells::near_cubes ? "near_cubes" : "box_proportions");
          },
          [](WorldSettings& s, const std::string& v) {
            if (v == "near_cubes")
              s.morton_cells = MortonCells::near_cubes;
            else if (v == "box_proportions")
              s.morton_cells = MortonCells::box_proportions;
            else
              throw InputError("WorldSettings.morton_cells: '" + v + "' is neither 'near_cubes' nor 'box_proportions'");
          },
          "the cells of the Morton curve sort_spatially orders along: 'near_cubes' (a World built now) or "
          "'box_proportions' (a state of an earlier version); a loaded state sets it");

  py::class_<World>(
      m, "World",
      "Spheres, walls and their contacts, advanced step by step (docs/python.md \"The World\").\n\n"
      "The sphere arrays (position, velocity, ...) are numpy views of the World's own memory: valid while "
      "the spheres stay as they are. Adding, removing or sorting spheres, loading a state or running a "
      "lab-test stage is refused (InputError) while a view is held: del it or keep a .copy(), and take a "
      "fresh view after.")
      .def(py::init<>())
      .def_property_readonly(
          "settings", [](World& w) -> WorldSettings& { return w.settings; },
          py::return_value_policy::reference_internal, "WorldSettings, changed in place")
      .def("add_material", &World::add_material, py::arg("material"),
           "Adds a Material; returns its index (the `material` of add_sphere). Raises InputError for a value out "
           "of range.")
      .def(
          "add_sphere",
          [](World& w, const std::array<double, 3>& centre, double radius, std::uint16_t material) {
            refuse_while_viewed(w, "World.add_sphere");
            return w.add_sphere(to_vec3(centre), radius, material);
          },
          py::arg("centre"), py::arg("radius"), py::arg("material") = 0,
          "Adds a sphere at rest.\n\ncentre: (3,) m; radius: m; material: an index of add_material. Returns its "
          "index.\n"
          "Raises InputError while a view of the sphere arrays is held (it moves them), or for a radius below 1 nm.")
      .def(
          "add_spheres",
          [](World& w, py::array_t<double, py::array::c_style | py::array::forcecast> centres,
             py::array_t<double, py::array::c_style | py::array::forcecast> radii, std::uint16_t material) {
            refuse_while_viewed(w, "World.add_spheres");
            if (centres.ndim() != 2 || centres.shape(1) != 3)
              throw InputError("add_spheres: centres must have shape (N, 3), m");
            if (radii.ndim() != 1 || radii.shape(0) != centres.shape(0))
              throw InputError("add_spheres: radii must have shape (N,) with N the number of centres");
            auto c = centres.unchecked<2>();
            auto r = radii.unchecked<1>();
            for (py::ssize_t i = 0; i < c.shape(0); ++i) w.add_sphere({c(i, 0), c(i, 1), c(i, 2)}, r(i), material);
          },
          py::arg("centres"), py::arg("radii"), py::arg("material") = 0,
          "Adds spheres at rest.\n\ncentres: (N, 3) m; radii: (N,) m; material: an index of add_material.\n"
          "Raises InputError for mismatched shapes, or while a view of the sphere arrays is held.")
      .def(
          "add_wall", [](World& w, const Wall& wall) { return w.add_wall(wall); }, py::arg("wall"),
          "Adds a Wall (plane_wall, mesh_wall, ...); returns its index. Reach it after with wall(name).")
      .def(
          "wall",
          [](py::object self, const py::object& key) {
            World& w = self.cast<World&>();
            return WallHandle{&w, wall_index(w, key, "World.wall"), self};
          },
          py::arg("name_or_index"),
          "The WallHandle of a wall, by its name (a lab test's: 'bottom', 'left', 'right', 'top'; 'x-' … 'z+' in "
          "the cube) or its index.\nRaises InputError for an unknown name or an index out of range.")
      .def_property_readonly(
          "wall_count", [](const World& w) { return w.walls.size(); }, "int")
      .def(
          "set_domain",
          [](World& w, const std::array<double, 3>& lower, const std::array<double, 3>& upper,
             const std::array<bool, 3>& periodic) {
            w.domain = {to_vec3(lower), to_vec3(upper), periodic};
          },
          py::arg("lower"), py::arg("upper"), py::arg("periodic") = std::array<bool, 3>{false, false, false},
          "Sets the box: lower, upper (3,) m, and which of its axes are periodic ((3,) bool); spheres leaving a "
          "periodic axis come back on the other side.")
      .def(
          "add_controller", [](World& w, py::function f) { w.controllers.push_back(python_controller(std::move(f))); },
          py::arg("controller"),
          "Adds controller(world), called in every step after the forces are known and before the walls move: "
          "set wall velocities there (a servo, a loading of your own). It runs with the GIL held.")
      .def(
          "clear_controllers", [](World& w) { w.controllers.clear(); }, "Removes every controller.")
      .def("prepare", &World::prepare, py::call_guard<py::gil_scoped_release>(),
           "Builds what the first step needs (neighbour lists, the time step, the contacts) without stepping; "
           "step() does it itself when due. Raises InputError for spheres past the blow-up guard.")
      .def("update_materials", &World::update_materials,
           "Makes changed Material values (e.g. a friction angle set between stages) take effect in the contacts.")
      .def(
          "step", [](World& w, std::uint64_t steps) { return run_world(w, steps, py::none(), 0); },
          py::arg("steps") = 1,
          "Advances `steps` time steps (GIL released); returns the steps taken.\nRaises NumericalError past the "
          "blow-up guard, KeyboardInterrupt on Ctrl-C (between two steps).")
      .def("run", &run_world, py::arg("steps"), py::arg("callback") = py::none(), py::arg("every") = 1,
           "Advances `steps` time steps, calling callback(world) every `every` steps; a callback that returns "
           "False ends the run there.\nReturns the steps taken. Raises InputError for every = 0 with a callback, "
           "NumericalError, KeyboardInterrupt as step().")
      .def(
          "sort_spatially",
          [](World& w) {
            refuse_while_viewed(w, "World.sort_spatially");
            w.sort_spatially();
          },
          "Reorders the spheres along a space-filling curve (faster steps; the same physics, other bits). Raises "
          "InputError while a view of the sphere arrays is held.")
      .def("invalidate_neighbors", &World::invalidate_neighbors,
           "Rebuilds the neighbour lists before the next step: call it after moving spheres or walls by hand.")
      .def(
          "set_radii",
          [](World& w, py::array_t<double, py::array::c_style | py::array::forcecast> r) {
            if (r.ndim() != 1 || static_cast<std::size_t>(r.shape(0)) != w.particles.size())
              throw InputError("set_radii: one radius per sphere");
            w.set_radii(std::vector<double>(r.data(), r.data() + r.shape(0)));
          },
          py::arg("radii"),
          "Sets every radius: radii (N,) m; the masses and inertias follow. Raises InputError for a wrong length.")
      .def(
          "remove_spheres",
          [](World& w, py::array_t<bool, py::array::c_style | py::array::forcecast> mask) {
            refuse_while_viewed(w, "World.remove_spheres");
            if (mask.ndim() != 1 || static_cast<std::size_t>(mask.shape(0)) != w.particles.size())
              throw InputError("remove_spheres: one flag per sphere");
            std::vector<std::uint8_t> remove(mask.data(), mask.data() + mask.shape(0));
            return w.remove_spheres(remove);
          },
          py::arg("mask"),
          "Removes the spheres where mask (N,) bool is True, keeping the others' contacts; returns how many.\n"
          "Raises InputError for a wrong length, or while a view of the sphere arrays is held.")
      .def("save_state", &World::save_state, py::arg("path"), py::arg("note") = std::string(),
           "Writes the whole state (spheres, contacts with their history, walls, time) to `path`, with a note; "
           "load_state reads it back bit for bit.")
      .def(
          "load_state",
          [](World& w, const std::string& path) {
            refuse_while_viewed(w, "World.load_state");
            return w.load_state(path);
          },
          py::arg("path"),
          "Reads a state written by save_state (or a run's specimen.state) into this World, whose materials and "
          "walls must match; returns the note stored with it.\nRaises InputError for a damaged file, a mismatch, "
          "or while a view of the sphere arrays is held.")
      .def_property_readonly(
          "sphere_count", [](const World& w) { return w.particles.size(); }, "int")
      .def_property_readonly("time", &World::time, "s")
      .def_property_readonly("step_count", &World::step_count, "steps taken")
      .def_property_readonly("time_step", &World::time_step, "s")
      .def_property_readonly("critical_time_step", &World::critical_time_step, "s, last estimate")
      .def_property_readonly("contact_count", &World::contact_count, "touching sphere pairs")
      .def_property_readonly("sums_in_pair_pass", &World::sums_in_pair_pass,
                             "whether the last step added the contact forces to the spheres in the pair pass "
                             "(docs/engine.md \"One step\")")
      .def_property_readonly("gathered_sphere_count", &World::gathered_sphere_count,
                             "spheres that pairs of two threads' ranges touch, which the last step, summing in the "
                             "pair pass, summed from their rows; 0 with one thread or where it gathered every sphere")
      .def("kinetic_energy", &World::kinetic_energy, "The spheres' kinetic energy, translation and rotation, J.")
      .def("state_hash", &World::state_hash,
           "A 64-bit hash of the dynamic state: the same on any thread count (the determinism check).")
      .def(
          "unbalanced_force_ratio", [](const World& w) { return unbalanced_force_ratio(w); },
          "The mean unbalanced force over the mean contact force, -: near 0 at rest (preparation ends below 0.01).")
      .def(
          "coordination_number", [](const World& w) { return coordination_number(w); },
          "2C/N, the contacts per sphere (the paper's count; docs/configuration.md \"coordination_number\").")
      .def("cell_average", &cell_average_of, py::arg("lower"), py::arg("upper"),
           "Averages over the box [lower, upper] (m): spheres (by centre), volume (m³), solid_volume (m³, "
           "exact), void_ratio, displacement (m), rotation (rad), stress (Pa, compression positive) and "
           "couple_stress (N/m), 3 × 3 (docs/physics.md \"Micro-to-macro\")")
      .def("contacts", &contacts_of,
           "The touching sphere pairs as a dict of arrays: first, second (indices, (C,)), force_on_second (N, "
           "(C, 3)), branch (m, (C, 3), from the first sphere's centre to the second's image in reach).")
      // Views of the World's own memory (writeable where a state variable).
      .def_property_readonly(
          "position", [](py::object s) { return vec3_view(s.cast<World&>().particles.position, s, "position", true); },
          "m, (N, 3)")
      .def_property_readonly(
          "velocity", [](py::object s) { return vec3_view(s.cast<World&>().particles.velocity, s, "velocity", true); },
          "m/s, (N, 3), at the half step")
      .def_property_readonly(
          "angular_velocity",
          [](py::object s) {
            return vec3_view(s.cast<World&>().particles.angular_velocity, s, "angular_velocity", true);
          },
          "rad/s, (N, 3)")
      .def_property_readonly(
          "force", [](py::object s) { return vec3_view(s.cast<World&>().particles.force, s, "force", false); },
          "N, (N, 3), of the last step")
      .def_property_readonly(
          "torque", [](py::object s) { return vec3_view(s.cast<World&>().particles.torque, s, "torque", false); },
          "N·m, (N, 3), of the last step")
      .def_property_readonly(
          "rotation", [](py::object s) { return vec3_view(s.cast<World&>().particles.rotation, s, "rotation", false); },
          "rad, (N, 3), ∫ω dt")
      .def_property_readonly(
          "displacement",
          [](py::object s) { return vec3_view(s.cast<World&>().particles.displacement, s, "displacement", false); },
          "m, (N, 3), ∫v dt since the stage began")
      .def_property_readonly(
          "radius", [](py::object s) { return column_view(s.cast<World&>().particles.radius, s, "radius"); }, "m, (N,)")
      .def_property_readonly(
          "mass", [](py::object s) { return column_view(s.cast<World&>().particles.mass, s, "mass"); }, "kg, (N,)")
      .def_property_readonly(
          "id", [](py::object s) { return column_view(s.cast<World&>().particles.id, s, "id"); },
          "(N,), each sphere's number in the order it was added (kept through sorting and removal)")
      // Clumps (docs/engine.md "Clumps"): rigid bodies of member spheres. The members
      // are spheres of the arrays above; the bodies' own state is read here.
      .def(
          "add_clump_template",
          [](World& w, py::array_t<double, py::array::c_style | py::array::forcecast> members) {
            if (members.ndim() != 2 || members.shape(1) != 4)
              throw InputError("add_clump_template: members must have shape (M, 4): x, y, z, r (m)");
            auto m = members.unchecked<2>();
            std::vector<ClumpMember> list;
            for (py::ssize_t i = 0; i < m.shape(0); ++i) list.push_back({{m(i, 0), m(i, 1), m(i, 2)}, m(i, 3)});
            return w.add_clump_template(ClumpTemplate::from_members(list));
          },
          py::arg("members"),
          "A clump's shape from its members, (M, 4) rows of x, y, z, r (m), in any frame: its union's volume, "
          "centroid and principal inertia are integrated once (docs/engine.md \"Clumps\"). Returns its index for "
          "add_clump.\nRaises InputError for a member inside another, a radius not positive, members not one piece.")
      .def(
          "add_clump",
          [](World& w, std::uint32_t shape, const std::array<double, 3>& centre, const std::array<double, 4>& q,
             std::uint16_t material, double size) {
            refuse_while_viewed(w, "World.add_clump");
            if (shape >= w.clumps.templates.size())
              throw InputError(fmt::format("add_clump: no clump template {} (add_clump_template gives them)", shape));
            const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            if (!(n > 0.0) || !std::isfinite(n))
              throw InputError("add_clump: orientation must be a quaternion (w, x, y, z) of non-zero length");
            const Quaternion unit{q[0] / n, {q[1] / n, q[2] / n, q[3] / n}};
            return w.add_clump(shape, to_vec3(centre), unit, material, size);
          },
          py::arg("template"), py::arg("centre"), py::arg("orientation") = std::array<double, 4>{1, 0, 0, 0},
          py::arg("material") = 0, py::arg("size") = 1.0,
          "Adds a rigid body of template `template` at rest: its centroid at centre (3,) m, turned by orientation "
          "(w, x, y, z) (body axes → world axes; normalised here), at `size` times its template; its members are "
          "spheres of `material`. Returns the body's index.\nRaises InputError while a view is held, or for an "
          "unknown template.")
      .def_property_readonly(
          "clump_count", [](const World& w) { return w.clumps.size(); }, "int, rigid bodies")
      .def_property_readonly("grain_count", &World::grain_count, "int: spheres of their own, and each clump once")
      .def("solid_volume", &World::solid_volume, "m³, of the grains: the spheres', each clump's union")
      .def(
          "grain_diameters", [](const World& w) { return py::array_t<double>(py::cast(w.grain_diameters())); },
          "m, (G,): the spheres' of their own, then each clump's equivalent-volume diameter")
      .def_property_readonly(
          "body_of",
          [](const World& w) {
            py::array_t<std::int64_t> a(static_cast<py::ssize_t>(w.particles.size()));
            auto v = a.mutable_unchecked<1>();
            for (std::size_t i = 0; i < w.particles.size(); ++i) {
              const bool own = w.clumps.body_of.empty() || w.clumps.body_of[i] == Clumps::kNoBody;
              v(static_cast<py::ssize_t>(i)) = own ? -1 : static_cast<std::int64_t>(w.clumps.body_of[i]);
            }
            return a;
          },
          "(N,) int, a copy: each sphere's clump, -1 for a sphere of its own")
      .def_property_readonly(
          "body_position",
          [](py::object s) { return vec3_view(s.cast<World&>().clumps.position, s, "body_position", false); },
          "m, (B, 3), the clumps' centroids")
      .def_property_readonly(
          "body_velocity",
          [](py::object s) { return vec3_view(s.cast<World&>().clumps.velocity, s, "body_velocity", false); },
          "m/s, (B, 3), at the half step")
      .def_property_readonly(
          "body_angular_momentum",
          [](py::object s) {
            return vec3_view(s.cast<World&>().clumps.angular_momentum, s, "body_angular_momentum", false);
          },
          "N·m·s, (B, 3), world axes, at the half step")
      .def_property_readonly(
          "body_angular_velocity",
          [](const World& w) {
            py::array_t<double> a({static_cast<py::ssize_t>(w.clumps.size()), py::ssize_t{3}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t b = 0; b < w.clumps.size(); ++b) {
              const Vec3 omega = w.clumps.angular_velocity(b);
              for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(b), k) = omega[k];
            }
            return a;
          },
          "rad/s, (B, 3), a copy: I⁻¹·L in world axes")
      .def_property_readonly(
          "body_orientation",
          [](const World& w) {
            py::array_t<double> a({static_cast<py::ssize_t>(w.clumps.size()), py::ssize_t{4}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t b = 0; b < w.clumps.size(); ++b) {
              const Quaternion& q = w.clumps.orientation[b];
              const auto i = static_cast<py::ssize_t>(b);
              v(i, 0) = q.w;
              v(i, 1) = q.v.x;
              v(i, 2) = q.v.y;
              v(i, 3) = q.v.z;
            }
            return a;
          },
          "(B, 4), a copy: each clump's unit quaternion (w, x, y, z), body axes → world axes")
      .def_property_readonly(
          "body_mass", [](py::object s) { return column_view(s.cast<World&>().clumps.mass, s, "body_mass"); },
          "kg, (B,): the union's volume × density")
      .def_property_readonly(
          "body_inertia",
          [](const World& w) {
            py::array_t<double> a({static_cast<py::ssize_t>(w.clumps.size()), py::ssize_t{3}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t b = 0; b < w.clumps.size(); ++b)
              for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(b), k) = w.clumps.inertia[b][k];
            return a;
          },
          "kg·m², (B, 3), a copy: the principal moments about the body axes, ascending");
}

}  // namespace sandwall::python
