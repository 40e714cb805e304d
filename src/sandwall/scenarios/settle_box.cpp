#include "sandwall/scenarios/settle_box.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/random.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/io/packing_file.hpp"
#include "sandwall/scenarios/grain_growth.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {
namespace {

std::string default_run_directory() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string("runs/settle-") + stamp;
}

}  // namespace

SettleResult run_settle_box(const SettleOptions& o) {
  if (!(o.d_min > 0.0 && o.d_max >= o.d_min)) throw InputError("settle: need 0 < d_min ≤ d_max");
  if (o.spheres == 0) throw InputError("settle: need at least one sphere");
  const double spacing = kGridSpacingDmax * o.d_max;
  const auto per_row = static_cast<std::size_t>(std::max(0.0, std::floor(o.box_width / spacing)));
  if (per_row < 1) throw InputError("settle: box_width must exceed 1.05 × d_max");

  World world;
  world.settings.gravity = {0.0, -9.81, 0.0};
  world.settings.threads = o.threads;
  world.add_material(Material{});
  Random random(o.seed);
  const auto layers = (o.spheres + per_row * per_row - 1) / (per_row * per_row);
  const double height = (static_cast<double>(layers) + 1.0) * spacing;
  for (std::size_t i = 0; i < o.spheres; ++i) {
    const std::size_t ix = i % per_row, iz = (i / per_row) % per_row, iy = i / (per_row * per_row);
    const double r = 0.5 * random.uniform(o.d_min, o.d_max);
    world.add_sphere({(static_cast<double>(ix) + 0.5) * spacing, (static_cast<double>(iy) + 0.5) * spacing,
                      (static_cast<double>(iz) + 0.5) * spacing},
                     r);
  }
  const double w = static_cast<double>(per_row) * spacing;
  world.add_wall(make_plane_wall("floor", {0, 0, 0}, {0, 1, 0}));
  world.add_wall(make_plane_wall("x-", {0, 0, 0}, {1, 0, 0}));
  world.add_wall(make_plane_wall("x+", {w, 0, 0}, {-1, 0, 0}));
  world.add_wall(make_plane_wall("z-", {0, 0, 0}, {0, 0, 1}));
  world.add_wall(make_plane_wall("z+", {0, 0, w}, {0, 0, -1}));
  world.domain = {{0, 0, 0}, {w, height, w}, {false, false, false}};
  world.sort_spatially();
  world.prepare();

  SettleResult result;
  result.run_directory = o.run_directory.empty() ? default_run_directory() : o.run_directory;
  std::filesystem::create_directories(result.run_directory);
  std::ofstream series(result.run_directory + "/series.csv");
  if (!series) throw InputError(result.run_directory + ": cannot write series.csv");
  series << "time_s,kinetic_energy_J,contacts,coordination_number,unbalanced_force_ratio,top_m,time_step_s\n";

  const auto wall_start = std::chrono::steady_clock::now();
  auto last_progress = wall_start;
  // On a terminal the progress line is rewritten in place; in a log, one line every 10 s.
  const bool terminal = isatty(fileno(stderr)) != 0;
  const std::chrono::seconds progress_interval{terminal ? 1 : 10};
  const std::uint64_t record_every = 500;
  for (;;) {
    world.step();
    if (world.step_count() % record_every != 0) continue;
    double top = 0.0;
    for (std::size_t i = 0; i < world.particles.size(); ++i)
      top = std::max(top, world.particles.position[i].y + world.particles.radius[i]);
    const double ufr = unbalanced_force_ratio(world);
    series << fmt::format("{:.9e},{:.9e},{},{:.6f},{:.6e},{:.9e},{:.6e}\n", world.time(), world.kinetic_energy(),
                          world.contact_count(), coordination_number(world), ufr, top, world.time_step());
    const auto now = std::chrono::steady_clock::now();
    if (o.progress && now - last_progress > std::chrono::seconds(1)) {
      const double elapsed = std::chrono::duration<double>(now - wall_start).count();
      std::fprintf(stderr, "\rsettle  t=%.4f s  steps=%llu  %.0f steps/s  unbalanced=%.3g  contacts=%zu   ",
                   world.time(), static_cast<unsigned long long>(world.step_count()), world.step_count() / elapsed, ufr,
                   world.contact_count());
      last_progress = now;
    }
    result.unbalanced_force = ufr;
    if (world.time() >= o.min_time && ufr < o.unbalanced_force_threshold) {
      result.settled = true;
      break;
    }
    if (world.time() >= o.max_time) break;
  }
  if (o.progress && terminal) std::fprintf(stderr, "\n");

  double top = 0.0, solid = 0.0;
  Packing packing;
  for (std::size_t i = 0; i < world.particles.size(); ++i) {
    const double r = world.particles.radius[i];
    top = std::max(top, world.particles.position[i].y + r);
    solid += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    packing.centres.push_back(world.particles.position[i]);
    packing.radii.push_back(r);
  }
  packing.box = {w, top, w};
  write_packing(result.run_directory + "/packing.txt", packing);
  result.time = world.time();
  result.steps = world.step_count();
  result.coordination = coordination_number(world);
  // Void ratio of the settled bed, its height taken at the highest grain top: an
  // upper bound, since the free surface is rough.
  result.void_ratio = w * top * w / solid - 1.0;

  nlohmann::json summary = {
      {"scenario", "settle_box"},
      {"sandwall_version", fmt::format("{} (commit {})", kVersion, kCommit)},
      {"spheres", world.particles.size()},
      {"settled", result.settled},
      {"time_s", result.time},
      {"steps", result.steps},
      {"time_step_s", world.time_step()},
      {"time_step_fraction_of_critical", world.time_step() / world.critical_time_step()},
      {"unbalanced_force_ratio", result.unbalanced_force},
      {"coordination_number", result.coordination},
      {"bed_height_m", top},
      {"void_ratio_upper_bound", result.void_ratio},
      {"seed", o.seed},
  };
  std::ofstream(result.run_directory + "/summary.json") << summary.dump(2) << "\n";
  return result;
}

}  // namespace sandwall
