// `sandwall settle`, a small demo of the engine on its own: a packing of sand grains
// (the wall shear test's sizes, d = 0.25–0.75 mm, the Table 1 material)
// placed on a grid in a walled box and settled under gravity until it is at rest.
// Writes a run directory with the series, the settled packing and a summary.
#pragma once

#include <cstdint>
#include <string>

namespace sandwall {

struct SettleOptions {
  std::size_t spheres = 1000;
  double d_min = 0.25e-3;     // m
  double d_max = 0.75e-3;     // m
  double box_width = 5.0e-3;  // m, in x and z
  std::uint64_t seed = 1;
  double unbalanced_force_threshold = 0.01;  // -, settled when below (after min_time)
  double min_time = 0.05;                    // s, simulated, lets the grains fall first
  double max_time = 0.5;                     // s, simulated
  int threads = 0;
  std::string run_directory;  // empty: runs/settle-<date-time>
  bool progress = true;
};

struct SettleResult {
  std::string run_directory;
  double time = 0.0;  // s, simulated
  std::uint64_t steps = 0;
  double unbalanced_force = 0.0;
  double coordination = 0.0;
  double void_ratio = 0.0;
  bool settled = false;
};

SettleResult run_settle_box(const SettleOptions& options);

}  // namespace sandwall
