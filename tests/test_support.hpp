// Helpers shared by the test layers: small worlds built in a few lines.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sandwall/core/random.hpp"
#include "sandwall/walls/wall.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall::testing {

// Table 1 material with the given friction and rolling switch.
inline Material table1(double friction_deg = 18.0, bool rolling = true) {
  Material m;
  m.friction_angle = from_degrees(friction_deg);
  m.rolling = rolling;
  return m;
}

// One thread, a 1 ns step and Table 1 without friction or rolling resistance: grains
// placed touching barely move in one step, so after it the contacts are the ones they
// were placed with (the analysis tests that count contacts).
inline void settings_for_placed_contacts(World& w) {
  w.settings.threads = 1;
  w.settings.time_step = 1e-9;
  w.add_material(table1(0.0, false));
}

// A cube of side `side` from the origin, walled in x and y, periodic in z: the box
// of the growth and reordering tests.
inline void wall_in_cube(World& w, double side) {
  w.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}));
  w.add_wall(make_plane_wall("x+", {side, 0, 0}, {-1, 0, 0}));
  w.add_wall(make_plane_wall("y-", {0, 0, 0}, {0, 1, 0}));
  w.add_wall(make_plane_wall("y+", {0, side, 0}, {0, -1, 0}));
  w.domain = {{0, 0, 0}, {side, side, side}, {false, false, true}};
}

inline double sphere_mass(double r, double density = 2600.0) { return density * 4.0 / 3.0 * M_PI * r * r * r; }

// Linear law normal stiffnesses (docs/physics.md): sphere pair K_n = 2·E_c·R*, wall K_n with k = 2.
inline double pair_stiffness(double ra, double rb, double e = 300e6) { return 2.0 * e * ra * rb / (ra + rb); }
inline double wall_stiffness(double r, double e = 300e6) { return 4.0 / 3.0 * e * r; }

inline std::string temp_path(const std::string& name) {
  return (std::string(::testing::TempDir()) + "/sandwall_" + name);
}

// temp_path(name), emptied: a fresh place for a test's run directory.
inline std::string fresh_temp_path(const std::string& name) {
  const std::string path = temp_path(name);
  std::filesystem::remove_all(path);
  return path;
}

inline void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

inline std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace sandwall::testing
