#include "sandwall/scenarios/triaxial.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/analysis/triaxial_response.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/io/plotting.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/cube_specimen.hpp"

namespace sandwall {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Everything the triaxial test reads from its configuration, defaults written once.
struct TriaxialParams {
  RunSettings run;
  MaterialSettings material;
  GrainSettings grains;
  WorldSettings world;
  CompactionParams compaction;
  std::string specimen_file;         // a saved specimen to start from (skips preparation)
  double confining_stress = 200e3;   // Pa, σc
  double strain_rate = 0.0;          // 1/s, axial
  double final_strain = 0.10;        // -
  double record_strain = 1e-4;       // -, between records
  double fine_record_strain = 1e-5;  // -, between records up to fine_until
  double fine_until = 5e-3;          // -
  double elastic_strain = 1e-3;      // -, E and ν fitted over ε1 ∈ [0, this]
  double dilatancy_window = 0.01;    // -
};

TriaxialParams read_params(Config& c) {
  TriaxialParams p;
  c.choice("scenario", "triaxial", {"triaxial"});
  const std::string stem = std::filesystem::path(c.name()).stem().string();
  p.run = read_run(c, "runs/" + (stem.empty() ? std::string("triaxial") : stem));
  p.material = read_material(c);
  p.grains = read_grains(c, 2.5e-3, 7.5e-3, 8000);
  read_time(c, p.world);
  p.world.threads = p.run.threads;

  p.confining_stress = c.real("triaxial.confining_stress", 200e3, Bounds::positive(), "Pa");
  CompactionParams& k = p.compaction;
  k.stress = p.confining_stress;
  if (c.has("specimen.target_void_ratio"))
    k.target_void_ratio = c.real("specimen.target_void_ratio", 0.53, Bounds::positive(), "-");
  k.void_ratio_tolerance = c.real("specimen.void_ratio_tolerance", 0.005, Bounds::positive(), "-");
  k.friction = degrees(c.real("specimen.compaction_friction_deg", p.material.material.friction_angle * kRadToDeg,
                              Bounds::closed(0.0, 89.0), "degrees, used without a target void ratio"));
  if (k.target_void_ratio && c.has("specimen.compaction_friction_deg"))
    c.fail("specimen.compaction_friction_deg",
           "give either specimen.target_void_ratio (μ_c is then searched) or a fixed compaction friction, not both");
  k.unbalanced_force = c.real("specimen.unbalanced_force", 0.01, Bounds::positive(), "-, settled below");
  k.stress_tolerance = c.real("specimen.stress_tolerance", 0.01, Bounds::positive(), "-, relative");
  k.wall_max_speed = c.real("specimen.wall_max_speed", 0.2, Bounds::positive(), "m/s");
  k.servo_gain = c.real("specimen.servo_gain", 0.2, Bounds{0.0, 1.0, true, false}, "-");
  k.max_steps = static_cast<std::uint64_t>(c.integer("specimen.max_steps", 3'000'000, 1, 1'000'000'000));
  k.max_iterations = static_cast<int>(c.integer("specimen.max_iterations", 12, 2, 100));
  p.specimen_file = c.text("specimen.load", "");

  const double d50 = p.grains.distribution.nominal_d50();
  const bool has_rate = c.has("triaxial.axial_strain_rate"), has_i = c.has("triaxial.inertial_number");
  if (has_rate && has_i)
    c.fail("triaxial.inertial_number", "give triaxial.axial_strain_rate or triaxial.inertial_number, not both");
  if (has_rate) {
    p.strain_rate = c.real("triaxial.axial_strain_rate", 0.1, Bounds::positive(), "1/s");
  } else {
    // I = ε̇·d50·√(ρ/p) at p = σc (PHYSICS.md "Quasi-static control").
    const double inertial = c.real("triaxial.inertial_number", 1e-4, Bounds::positive(), "-");
    p.strain_rate = inertial / (d50 * std::sqrt(p.material.material.density / p.confining_stress));
  }
  p.final_strain = c.real("triaxial.final_axial_strain", 0.10, Bounds{0.0, 0.5, true, false}, "-");
  p.record_strain = c.real("triaxial.record_strain", 1e-4, Bounds::positive(), "-");
  p.fine_record_strain = c.real("triaxial.fine_record_strain", 1e-5, Bounds::positive(), "-");
  p.fine_until = c.real("triaxial.fine_until", 5e-3, Bounds::non_negative(), "-");
  p.elastic_strain = c.real("triaxial.elastic_strain", 1e-3, Bounds::positive(), "-");
  p.dilatancy_window = c.real("triaxial.dilatancy_window", 0.01, Bounds::positive(), "-");
  if (p.elastic_strain >= p.final_strain)
    c.fail("triaxial.elastic_strain", "must be smaller than triaxial.final_axial_strain");
  c.reject_unknown();
  return p;
}

// Progress lines: rewritten in place on a terminal, one per interval in a log.
class Progress {
 public:
  Progress(bool enabled, double interval_s)
      : enabled_(enabled), terminal_(isatty(fileno(stdout)) != 0), interval_(terminal_ ? 1.0 : interval_s) {}
  void operator()(const std::string& stage, const std::string& text) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < interval_ && stage == stage_) return;
    last_ = now;
    stage_ = stage;
    std::printf(terminal_ ? "\r%-24s %s\x1b[K" : "%-24s %s\n", stage.c_str(), text.c_str());
    std::fflush(stdout);
  }
  void end_line() {
    if (enabled_ && terminal_) std::printf("\n");
  }

 private:
  bool enabled_, terminal_;
  double interval_;
  std::chrono::steady_clock::time_point last_{};
  std::string stage_;
};

}  // namespace

std::string run_triaxial(Config& config, bool check_only, const TriaxialOptions& options) {
  const TriaxialParams p = read_params(config);
  if (check_only) return p.run.output;

  RunDirectory dir(p.run.output);
  dir.write_text("config.effective.toml", config.effective());
  std::filesystem::remove(dir.file("log.txt"));
  Progress progress(options.progress, p.run.progress_interval);
  const auto report = [&](const std::string& stage, const std::string& text) { progress(stage, text); };

  CubeSpecimen specimen;
  try {
    // --- prepare -------------------------------------------------------------------
    const auto make = [&] { return CubeSpecimen::place(p.grains, p.material, p.world, p.run.seed); };
    CompactionResult compaction;
    std::vector<double> diameters;
    if (!p.specimen_file.empty()) {
      specimen = make();  // same walls and grains as the run that saved it
      specimen.world.load_state(p.specimen_file);
      dir.log("loaded specimen " + p.specimen_file);
    } else {
      dir.log(fmt::format("preparing {} grains ({}, d = {:.3g}–{:.3g} m) at σc = {:.0f} kPa", p.grains.count,
                          p.grains.distribution.describe(), p.grains.distribution.d_min(),
                          p.grains.distribution.d_max(), p.confining_stress / 1e3));
      compaction = prepare_specimen(make, p.compaction, specimen, report);
      progress.end_line();
      dir.log(fmt::format("compacted: μ_c = {:.3f}°, e = {:.4f} after {} compaction(s)", compaction.friction_deg,
                          compaction.void_ratio, compaction.iterations));
      // --- isotropic: the test friction, settled again at σc ------------------------
      specimen.world.materials[0].friction_angle = p.material.material.friction_angle;
      specimen.world.update_materials();
      specimen.settle(p.compaction, "isotropic", report);
      progress.end_line();
      specimen.world.save_state(dir.file("specimen.state"));
    }
    for (double r : specimen.world.particles.radius) diameters.push_back(2.0 * r);
    const GrainSizeSummary grains = summarize(diameters);
    World& world = specimen.world;
    const double e0 = specimen.void_ratio();
    dir.log(fmt::format(
        "specimen: {} grains, d50 = {:.3g} m, U_c = {:.2f}, e0 = {:.4f}, box {:.4g} × {:.4g} × {:.4g} m", grains.count,
        grains.d50, grains.uniformity, e0, specimen.size().x, specimen.size().y, specimen.size().z));

    // --- shear -----------------------------------------------------------------------
    world.controllers.clear();
    for (std::size_t wall : {x_minus, x_plus, z_minus, z_plus})
      world.controllers.push_back(
          specimen.servo(wall, p.confining_stress, p.compaction.servo_gain, p.compaction.wall_max_speed));
    const double h0 = specimen.size().y, v0 = specimen.volume();
    const double axial_speed = 0.5 * p.strain_rate * h0;  // m/s, each axial wall
    world.walls[y_minus].velocity = {0, axial_speed, 0};
    world.walls[y_plus].velocity = {0, -axial_speed, 0};
    const double d50 = p.grains.distribution.nominal_d50();

    CsvSeries series(dir.file("series.csv"),
                     "step,time_s,axial_strain,sigma1_Pa,sigma3_Pa,q_Pa,p_Pa,volumetric_strain,void_ratio,"
                     "coordination_number,unbalanced_force_ratio,inertial_number,sigma_x_Pa,sigma_z_Pa");
    std::vector<TriaxialPoint> points;
    double next_record = 0.0;
    double max_sigma3_error = 0.0;
    double inertial_sum = 0.0;
    int inertial_count = 0;
    const auto start = std::chrono::steady_clock::now();
    const std::uint64_t step0 = world.step_count();
    for (;;) {
      const double strain = 1.0 - specimen.size().y / h0;
      if (strain >= next_record || strain >= p.final_strain) {
        const double s1 = 0.5 * (specimen.wall_stress(y_minus) + specimen.wall_stress(y_plus));
        const double sx = 0.5 * (specimen.wall_stress(x_minus) + specimen.wall_stress(x_plus));
        const double sz = 0.5 * (specimen.wall_stress(z_minus) + specimen.wall_stress(z_plus));
        const double s3 = 0.5 * (sx + sz);
        const double mean = (s1 + 2.0 * s3) / 3.0;
        const double ev = 1.0 - specimen.volume() / v0;
        const double inertial = p.strain_rate * d50 * std::sqrt(p.material.material.density / std::max(mean, 1e-30));
        if (world.step_count() > step0) {
          max_sigma3_error = std::max(max_sigma3_error, std::abs(s3 / p.confining_stress - 1.0));
          inertial_sum += inertial;
          ++inertial_count;
        }
        series.row(
            fmt::format("{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{:.6e},{:.6e},{:.9e},{:.9e}",
                        world.step_count(), world.time(), strain, s1, s3, s1 - s3, mean, ev, specimen.void_ratio(),
                        coordination_number(world), unbalanced_force_ratio(world), inertial, sx, sz));
        points.push_back({strain, s1, s3, ev});
        next_record += strain < p.fine_until ? p.fine_record_strain : p.record_strain;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double steps_per_s = static_cast<double>(world.step_count() - step0) / std::max(elapsed, 1e-9);
        const double eta = strain > 0.0 ? elapsed * (p.final_strain - strain) / strain : 0.0;
        progress("shear",
                 fmt::format("ε1={:.4f}  σ1={:.1f} kPa  σ3={:.1f} kPa  εv={:+.4f}  {:.0f} steps/s  ETA {:.0f} s",
                             strain, s1 / 1e3, s3 / 1e3, ev, steps_per_s, eta));
        if (strain >= p.final_strain) break;
      }
      world.step();
    }
    progress.end_line();

    const TriaxialResponse r = analyse_triaxial(points, p.elastic_strain, p.dilatancy_window);
    nlohmann::json summary = {
        {"scenario", "triaxial"},
        {"spheres", world.particles.size()},
        {"grains",
         {{"d50_m", grains.d50},
          {"d50_number_m", grains.d50_number},
          {"d10_m", grains.d10},
          {"d60_m", grains.d60},
          {"uniformity_coefficient", grains.uniformity},
          {"d_min_m", grains.d_min},
          {"d_max_m", grains.d_max}}},
        {"confining_stress_kPa", p.confining_stress / 1e3},
        {"e0", e0},
        {"compaction",
         {{"mu_c_deg", compaction.friction_deg},
          {"iterations", compaction.iterations},
          {"void_ratio_after_compaction", compaction.void_ratio},
          {"from_saved_specimen", !p.specimen_file.empty()}}},
        {"E_MPa", r.young_modulus / 1e6},
        {"nu", r.poisson_ratio},
        {"E_nu_axial_strain_range", {0.0, r.elastic_strain}},
        {"E_nu_points", r.elastic_points},
        {"phi_max_deg", r.friction_angle_max * kRadToDeg},
        {"axial_strain_at_phi_max", r.strain_at_peak},
        {"psi_deg", r.dilatancy_angle * kRadToDeg},
        {"psi_axial_strain_window",
         {r.strain_at_max_dilation - 0.5 * r.dilatancy_window, r.strain_at_max_dilation + 0.5 * r.dilatancy_window}},
        {"axial_strain_rate_per_s", p.strain_rate},
        {"inertial_number", inertial_count ? inertial_sum / inertial_count : 0.0},
        {"sigma3_max_relative_error", max_sigma3_error},
        {"time_step_s", world.time_step()},
        {"time_step_fraction_of_critical", world.time_step() / world.critical_time_step()},
        {"shear_steps", world.step_count() - step0},
        {"final_axial_strain", p.final_strain},
    };
    dir.write_json("summary.json", summary);
    if (options.plots) dir.log(run_plot_script("triaxial.py", "'" + dir.path() + "'"));
    dir.log(fmt::format("E = {:.1f} MPa, ν = {:.3f}, φ_max = {:.1f}° at ε1 = {:.3f}, ψ = {:.1f}°; results in {}/",
                        r.young_modulus / 1e6, r.poisson_ratio, r.friction_angle_max * kRadToDeg, r.strain_at_peak,
                        r.dilatancy_angle * kRadToDeg, dir.path()));
  } catch (const NumericalError& e) {
    // Keep the state that failed for inspection; the run directory says what happened.
    if (specimen.world.particles.size() > 0) specimen.world.save_state(dir.file("failure.state"));
    dir.log(std::string("numerical failure: ") + e.what());
    throw;
  }
  return dir.path();
}

}  // namespace sandwall
