#include "sandwall/scenarios/wall_shear.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/analysis/stress_tensor.hpp"
#include "sandwall/analysis/wall_shear_response.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/plotting.hpp"
#include "sandwall/io/progress.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/memory_estimate.hpp"
#include "sandwall/scenarios/run_outputs.hpp"
#include "sandwall/scenarios/saved_state.hpp"
#include "sandwall/scenarios/shear_box.hpp"
#include "sandwall/scenarios/sphere_order.hpp"

namespace sandwall {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// A normal stress this far (relative) from σn during shearing is worth a warning.
constexpr double kServoWarning = 0.05;
// Steps between checks for grains that left the box.
constexpr std::uint64_t kLeakCheckSteps = 100;

// Everything the wall shear test reads from its configuration, defaults written once.
struct WallShearParams {
  RunSettings run;
  MaterialSettings material;
  GrainSettings grains;
  WorldSettings world;
  CompactionParams compaction;
  PlacementSettings placement;
  ShearBoxGeometry geometry;
  std::optional<PackingSpecimen> packing;  // a packing to start from (skips preparation)
  std::string specimen_file;               // a saved specimen to start from (skips preparation)
  double roughness = 1.0;                  // -, R_n (when no groove type is given)
  int groove_type = 0;                     // 1–5 (Fig. 26), 0: the roughness series
  double normal_stress = 100e3;            // Pa, σn
  double velocity = 0.0;                   // m/s, of the box along +x
  double displacement = 7e-3;              // m, final u_x
  double record_displacement = 1e-5;       // m, between records
  double ramp_displacement = 0.0;          // m, u_x over which the box reaches its velocity (default 0.1·d50)
  double residual_from = 3e-3;             // m, φw,res averaged over u_x ≥ this
  double peak_window = 0.0;                // m, φw,max from window means of this width (default 0.5·d50)
  double servo_max_speed = 0.2;            // m/s, of the top wall while shearing
  double servo_gain = 0.5;                 // -, of the top wall while shearing
  RunOutputSettings outputs;
  std::uint64_t checkpoint_steps = 200000;
  double checkpoint_minutes = 10.0;
  std::string state_note;  // stored with every state (saved_state.hpp)
  // The note the checkpoint a resume continues from carries: state_note, unless the
  // resume set a key (kResumeSettable), which the states written from then on record.
  std::string resumed_note;
};

// What a loaded specimen must share with the configuration that loads it: the
// grains, the box and the groove profile (the wall's friction is the test's).
const KeySelection kSpecimenKeys{{"scenario", "grains.", "box.", "wall."},
                                 {"box.wall_friction_deg", "box.wall_rolling", "box.wall_stiffness",
                                  "wall.friction_deg", "wall.rolling", "wall.stiffness"}};

WallShearParams read_params(Config& c) {
  WallShearParams p;
  const WallShearParams defaults;  // the getters' fallbacks: each default written once, above
  c.choice("scenario", "wall_shear", {"wall_shear"});
  const std::string stem = std::filesystem::path(c.name()).stem().string();
  p.run = read_run(c, "runs/" + (stem.empty() ? std::string("wall_shear") : stem));
  p.material = read_material(c);
  p.packing = read_packing_specimen(c, true);
  if (!p.packing) p.grains = read_grains(c, 0.25e-3, 0.75e-3, 0);
  read_time(c, p.world);
  p.world.threads = p.run.threads;
  // A packing's grains are the size unit of its test (packing_specimen.hpp).
  const double d50 = p.packing ? p.packing->d50 : p.grains.distribution.nominal_d50();
  const double d_max = p.packing ? p.packing->d_max : p.grains.distribution.d_max();

  ShearBoxGeometry& g = p.geometry;
  g.d50 = d50;
  if (p.packing) {
    // The box is the packing's: its length, its height (the h of γ̇ = v/h) and its
    // periodic width.
    g.length = p.packing->packing.box.x;
    g.height = p.packing->packing.box.y;
    g.width = p.packing->packing.box.z;
  } else {
    g.length = d50 * c.real("box.length_d50", 200.0, Bounds::positive(), "d50 (paper: 100 mm = 200·d50)");
    g.height = d50 * c.real("box.height_d50", 40.0, Bounds::positive(), "d50 (paper: 20 mm = 40·d50)");
    g.width = d50 * c.real("box.width_d50", 10.0, Bounds::positive(), "d50, periodic (paper: 5 mm = 10·d50)");
  }
  // The neighbour grid needs three cells across a periodic width (cells of
  // 2·R_max + skin; the skin defaults to a tenth of the mean radius ≈ d50/20).
  const double min_width = 3.0 * (d_max + (p.world.skin > 0.0 ? p.world.skin : 0.05 * d50));
  if (g.width < min_width)
    c.fail(p.packing ? "specimen.packing" : "box.width_d50",
           fmt::format("the periodic width {:.4g} m is below 3 × (d_max + skin) = {:.4g} m "
                       "({:.2f}·d50) that the periodic neighbour search needs",
                       g.width, min_width, min_width / d50));
  // What ShearBox::place would refuse, refused here already so that `check` does.
  if (!p.packing && g.length < 2.0 * 1.05 * d_max)
    c.fail("box.length_d50",
           fmt::format("the box length {:.4g} m holds fewer than two grains (d_max = {:.4g} m)", g.length, d_max));
  if (!p.packing && g.height < 2.0 * d_max)
    c.fail("box.height_d50",
           fmt::format("the specimen height {:.4g} m is less than two grains (d_max = {:.4g} m)", g.height, d_max));
  g.gap = d_max * c.real("box.gap_dmax", 1.0, Bounds::non_negative(), "d_max, side walls above the groove peaks");
  // The box's side and top walls are smooth by default: the paper gives a wall
  // friction only between grains and grooves, and in a box this short a rough side
  // wall adds its own shear to T (docs/engine.md "Shear box").
  g.gap_open_during_preparation = c.boolean("box.gap_open_during_preparation", false);
  g.box_surface = read_wall_surface(c, "box.wall_", 0.0, true, "side and top walls");

  const bool has_type = c.has("wall.groove_type");
  if (has_type && c.has("wall.roughness"))
    c.fail("wall.groove_type", "give wall.roughness (the R_n series) or wall.groove_type (Fig. 26), not both");
  if (has_type && c.has("wall.spacing_d50"))
    c.fail("wall.spacing_d50", "a groove type fixes its own spacing; drop wall.spacing_d50");
  try {
    if (has_type) {
      p.groove_type = static_cast<int>(c.integer("wall.groove_type", 1, 1, 5));
      g.bottom = SawToothProfile::groove_type(p.groove_type, d50);
      p.roughness = g.bottom.height / d50;
    } else {
      p.roughness = c.real("wall.roughness", 1.0, Bounds::closed(0.0, 10.0), "R_n = h_g/d50");
      const double spacing = c.real("wall.spacing_d50", 2.0, Bounds::positive(), "s_g/d50");
      g.bottom = SawToothProfile::from_roughness(p.roughness, d50, spacing);
    }
  } catch (const InputError& e) {
    c.fail(has_type ? "wall.groove_type" : "wall.roughness", e.what());
  }
  g.bottom_surface = read_wall_surface(c, "wall.", 18.0, true, "μ_w of the grooves");

  p.normal_stress = c.real("shear.normal_stress", defaults.normal_stress, Bounds::positive(), "Pa, σn");
  // In the shear box only the top wall moves, through ~4 times the final height:
  // a faster wall and more steps than the cube's.
  CompactionParams box_defaults;
  box_defaults.wall_max_speed = 1.0;
  box_defaults.max_steps = 5'000'000;
  p.compaction = read_compaction(c, p.normal_stress, p.material.material.friction_angle, box_defaults, !p.packing);
  if (!p.packing) {
    p.placement = read_placement(c, true);
    p.specimen_file = c.text("specimen.load", "");
  }
  if (!p.specimen_file.empty() &&
      (!std::filesystem::exists(p.specimen_file) || !std::filesystem::exists(p.specimen_file + ".json")))
    c.fail("specimen.load", "'" + p.specimen_file +
                                "' or its '.json' beside it does not exist (a specimen.state "
                                "of an earlier wall shear run)");
  g.estimated_void_ratio = p.compaction.target_void_ratio.value_or(0.55);

  const bool has_v = c.has("shear.velocity"), has_i = c.has("shear.inertial_number");
  if (has_v && has_i) c.fail("shear.inertial_number", "give shear.velocity or shear.inertial_number, not both");
  if (has_v) {
    p.velocity = c.real("shear.velocity", 0.01, Bounds::positive(), "m/s");
  } else {
    // I = γ̇·d50·√(ρ/σn) with γ̇ = v/h, the box velocity over the specimen height
    // (docs/model.md "Quasi-static control"; h from box.height_d50).
    const double inertial = c.real("shear.inertial_number", 1e-4, Bounds::positive(), "-, γ̇ = v/h");
    p.velocity = inertial * g.height / (d50 * std::sqrt(p.material.material.density / p.normal_stress));
  }
  p.displacement = c.real("shear.displacement", defaults.displacement, Bounds::positive(), "m, final u_x");
  g.travel = p.displacement;
  // The grains that fill the box, and the saw-tooth mesh (4 triangles a period)
  // over the box's length, its travel and the margins.
  check_memory(c,
               p.packing                 ? "specimen.packing"
               : c.has("box.length_d50") ? "box.length_d50"
                                         : "grains.d_min",
               p.packing ? static_cast<double>(p.packing->packing.centres.size())
                         : g.length * g.height * g.width / (1.0 + g.estimated_void_ratio) /
                               mean_grain_volume(p.grains.distribution),
               4.0 * (g.length + g.travel + 8.0 * d_max) / g.bottom.spacing);
  p.record_displacement = c.real("shear.record_displacement", defaults.record_displacement, Bounds::positive(), "m");
  p.ramp_displacement = c.real("shear.ramp_displacement", 0.1 * d50, Bounds::non_negative(),
                               "m, u_x over which the box speeds up to its velocity");
  p.residual_from = c.real("shear.residual_from", defaults.residual_from, Bounds::non_negative(), "m");
  p.peak_window = c.real("shear.peak_window", 0.5 * d50, Bounds::non_negative(),
                         "m of u_x over which φw is averaged to find φw,max (0: raw records)");
  if (p.residual_from >= p.displacement)
    c.fail("shear.residual_from", fmt::format("must be smaller than shear.displacement ({:.4g} m)", p.displacement));
  p.servo_max_speed =
      c.real("shear.servo_max_speed", defaults.servo_max_speed, Bounds::positive(), "m/s, top wall while shearing");
  // A gain of 1 corrects the whole force error against the top contacts' own
  // stiffness, an upper bound of the specimen's: no overshoot, and the lag behind a
  // dilating specimen is v_h·ΣK·dt/g, so a higher gain than compaction's holds σn closer.
  p.servo_gain =
      c.real("shear.servo_gain", defaults.servo_gain, Bounds{0.0, 1.0, true, false}, "-, top wall while shearing");
  RunOutputSettings& o = p.outputs;
  o.snapshot_peak = c.boolean("output.snapshot_peak", true);
  o.snapshot_end = c.boolean("output.snapshot_end", true);
  o.snapshot_displacements = c.reals("output.snapshots", {}, Bounds::non_negative(), "m of u_x");
  o.peak_window = p.peak_window;
  o.vtk_interval = c.real("output.vtk_interval", 1e-3, Bounds::non_negative(), "m of u_x; 0: no ParaView output");
  p.checkpoint_steps = static_cast<std::uint64_t>(
      c.integer("checkpoint.every_steps", static_cast<std::int64_t>(defaults.checkpoint_steps), 1, 1'000'000'000'000));
  p.checkpoint_minutes =
      c.real("checkpoint.every_minutes", defaults.checkpoint_minutes, Bounds::positive(), "minutes of wall time");
  c.reject_unknown();
  return p;
}

// The shear stage's own state besides the World: what a checkpoint must hold for the
// stage to continue exactly where it stopped.
struct ShearState {
  double h0 = 0.0;  // m, specimen height when shearing began
  double e0 = 0.0;
  double next_record = 0.0;  // m, u_x of the next record
  double max_sigma_n_error = 0.0;
  double sigma_n_error_sum = 0.0;
  double inertial_sum = 0.0;
  std::int64_t record_count = 0;
  std::uint64_t step0 = 0;  // World step at which shearing began
  double time0 = 0.0;       // s, World time at which shearing began
  std::int64_t leaked_preparation = 0;
  std::int64_t leaked_shear = 0;
  CompactionResult compaction;
  bool from_saved_specimen = false;
  SphereOrder order;                // the spheres' spatial order while shearing
  double preparation_wall_s = 0.0;  // s of wall time the preparation took (0 for a loaded specimen)
  double shear_wall_s = 0.0;        // s of wall time of the shear up to the last checkpoint
  // -, σxx/σyy and σzz/σyy of the specimen when shearing began (eq. 8 over the box):
  // the lateral stress its preparation left.
  double lateral_stress_ratio = 0.0;
  double out_of_plane_stress_ratio = 0.0;
};

// Checkpoints carry it as JSON, one field list for both directions (fields missing
// from an older checkpoint keep their defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(ShearState, h0, e0, next_record, max_sigma_n_error, sigma_n_error_sum,
                                                inertial_sum, record_count, step0, time0, leaked_preparation,
                                                leaked_shear, compaction, from_saved_specimen, order,
                                                preparation_wall_s, shear_wall_s, lateral_stress_ratio,
                                                out_of_plane_stress_ratio)

const char* kSeriesHeader =
    "step,time_s,u_x_m,N_N,T_N,phi_w_deg,sigma_n_Pa,tau_Pa,eps_v_dilation,h_m,void_ratio,coordination_number,leaked,"
    "inertial_number,unbalanced_force_ratio,T_bottom_N,N_bottom_N,spheres";

// A stress ratio of the summary: null where there was no stress to divide (0).
nlohmann::json ratio_or_null(double ratio) { return ratio != 0.0 ? nlohmann::json(ratio) : nlohmann::json(nullptr); }

std::vector<WallShearPoint> read_series_points(const std::string& path) {
  std::vector<WallShearPoint> points;
  for (const auto& v : read_csv_rows(path))
    if (v.size() >= 9) points.push_back({v[2], v[5] / kRadToDeg, v[8]});
  return points;
}

// The box before preparation: the grains placed for their preparation, or the packing's.
ShearBox make_box(const WallShearParams& p) {
  return p.packing ? ShearBox::from_packing(p.geometry, *p.packing, p.material, p.world)
                   : ShearBox::place(p.geometry, p.grains, p.material, p.world, p.placement, p.run.seed);
}

// Everything after the configuration is read: prepare (or load), shear, summarise.
std::string execute(const WallShearParams& p, const RunDirectory& dir, const WallShearOptions& options, bool resume) {
  install_interrupt_handlers();
  const auto process_start = std::chrono::steady_clock::now();
  Progress progress(options.progress, p.run.progress_interval);
  const auto report = [&](const std::string& stage, const std::string& text) {
    if (interrupt_signal() != 0) throw Interrupted("interrupted during " + stage);
    progress(stage, text);
  };
  const auto make = [&] { return make_box(p); };
  ShearBox box;
  ShearState st;
  std::optional<CsvSeries> series;
  std::optional<nlohmann::json> checkpoint = resume ? read_checkpoint(dir) : std::nullopt;
  // A checkpoint of the preparation (a long one: the paper's box takes hours) resumes
  // the preparation; one of the shear, the shear.
  std::optional<nlohmann::json> preparation;
  if (checkpoint && checkpoint->value("stage", std::string("shear")) == "preparation") preparation.swap(checkpoint);
  try {
    if (checkpoint) {
      st = checkpoint->get<ShearState>();
      box = make();
      check_resumed_state(dir.path(), "the checkpoint", load_checkpoint_state(dir, *checkpoint, box.world),
                          p.resumed_note);
      box.solid_volume = checkpoint->at("solid_volume");
      series.emplace(
          CsvSeries::resume(dir.file("series.csv"), checkpoint->at("series_bytes").get<long>(), kSeriesHeader));
      dir.log(fmt::format("resumed from checkpoint at step {}", box.world.step_count()));
    } else {
      const std::string saved =
          !p.specimen_file.empty() ? p.specimen_file
          : std::filesystem::exists(dir.file("specimen.state")) && options.reuse_specimen && !preparation
              ? dir.file("specimen.state")
              : std::string();
      if (!saved.empty()) {
        // Built with the same walls as the run that saved it. The state holds the
        // material and the walls' surfaces as they were; this run's configuration
        // decides them (e.g. a specimen reused with another friction). The solid
        // volume is the specimen's own (its JSON).
        box = make();
        load_specimen(box.world, make().world, saved, saved == p.specimen_file, kSpecimenKeys, dir.path(),
                      p.state_note);
        std::ifstream in(saved + ".json");
        if (!in) throw InputError(saved + ".json: missing (the specimen's solid volume, leak count and compaction)");
        try {
          const nlohmann::json meta = nlohmann::json::parse(in);
          box.solid_volume = meta.at("solid_volume");
          st.leaked_preparation = meta.at("leaked");
          st.compaction = meta.at("compaction").get<CompactionResult>();
        } catch (const nlohmann::json::exception& e) {
          throw InputError(saved + ".json: unreadable (" + std::string(e.what()) + ")");
        }
        st.from_saved_specimen = true;
        dir.log("loaded specimen " + saved);
      } else if (p.packing) {
        // --- a packing, consolidated at σn with the test friction or as it is ------
        const auto prepare_start = std::chrono::steady_clock::now();
        box = make();
        dir.log(fmt::format("packing {}: {} grains, d50 = {:.4g} m, box {:.4g} × {:.4g} × {:.4g} m, e = {:.4f}",
                            p.packing->packing.path, box.world.particles.size(), p.geometry.d50, p.geometry.length,
                            box.height(), p.geometry.width, box.void_ratio()));
        st.order.sort(box.world);
        if (p.packing->consolidate) {
          const std::uint64_t steps = box.settle(p.compaction, "consolidation", report);
          progress.end_line();
          dir.log(fmt::format("consolidated at σn in {} steps, {:.1f} s: e = {:.4f}", steps,
                              seconds_since(prepare_start), box.void_ratio()));
        }
        st.preparation_wall_s = seconds_since(prepare_start);
        st.compaction.void_ratio = box.void_ratio();
        st.leaked_preparation = static_cast<std::int64_t>(box.leaked);
        box.world.save_state(dir.file("specimen.state"), p.state_note);
        dir.write_json(
            "specimen.state.json",
            {{"solid_volume", box.solid_volume}, {"leaked", st.leaked_preparation}, {"compaction", st.compaction}});
      } else {
        dir.log(
            fmt::format("preparing the specimen ({}, d = {:.3g}–{:.3g} m) in a box {:.4g} × {:.4g} × {:.4g} m "
                        "at σn = {:.0f} kPa",
                        p.grains.distribution.describe(), p.grains.distribution.d_min(), p.grains.distribution.d_max(),
                        p.geometry.length, p.geometry.height, p.geometry.width, p.normal_stress / 1e3));
        // Checkpoints of the preparation: every checkpoint.every_minutes and on an
        // interrupt, the World with the phase it is in, the search's finished trials
        // and the wall time so far.
        const double wall_before = preparation ? preparation->at("preparation_wall_s").get<double>() : 0.0;
        std::vector<CompactionTrial> finished = preparation
                                                    ? preparation->at("trials").get<std::vector<CompactionTrial>>()
                                                    : std::vector<CompactionTrial>{};
        const std::string resumed_phase = preparation ? preparation->at("phase").get<std::string>() : std::string();
        bool searching = true;
        double friction_now = 0.0;  // degrees, μ_c of the compaction under way
        auto last_checkpoint = std::chrono::steady_clock::now();
        const auto preparation_check = [&](const std::string& stage, std::uint64_t phase_start) {
          const bool stop = interrupt_signal() != 0;
          const auto now = std::chrono::steady_clock::now();
          if (!stop && std::chrono::duration<double>(now - last_checkpoint).count() < 60.0 * p.checkpoint_minutes)
            return;
          nlohmann::json driver = {{"stage", "preparation"},
                                   {"phase", stage == "growth" ? "growth"
                                             : searching       ? "compaction"
                                                               : "normal"},
                                   {"phase_start", phase_start},
                                   {"friction_deg", friction_now},
                                   {"trials", finished},
                                   {"compaction", st.compaction},
                                   {"order", st.order},
                                   {"leaked", box.leaked},
                                   {"solid_volume", box.solid_volume},
                                   {"preparation_wall_s", wall_before + seconds_since(process_start)}};
          write_checkpoint(dir, box.world, driver, 0, p.state_note);
          last_checkpoint = now;
          if (stop)
            throw Interrupted(
                fmt::format("interrupted during the preparation ({}, step {}); checkpoint written — "
                            "continue with `sandwall resume {}`",
                            stage, box.world.step_count(), dir.path()));
        };
        // The box of a checkpoint, as it was.
        const auto restore = [&] {
          box = make();
          check_resumed_state(dir.path(), "the checkpoint", load_checkpoint_state(dir, *preparation, box.world),
                              p.resumed_note);
          box.leaked = preparation->at("leaked").get<std::size_t>();
          box.solid_volume = preparation->at("solid_volume");
          box.preparation_check = preparation_check;
        };
        double compacted_s = 0.0;
        std::optional<std::uint64_t> normal_start;
        if (resumed_phase == "normal") {
          restore();
          st.compaction = preparation->at("compaction").get<CompactionResult>();
          st.order = preparation->at("order").get<SphereOrder>();
          normal_start = preparation->at("phase_start").get<std::uint64_t>();
          dir.log(fmt::format("resumed the preparation (normal load) at step {}", box.world.step_count()));
        } else {
          bool resumed = false;
          st.compaction = search_compaction_friction(
              p.compaction,
              [&](double friction_deg) {
                // A trial the stopped run finished: its result, as the search had it.
                for (const CompactionTrial& t : finished)
                  if (t.friction_deg == friction_deg) return std::make_pair(t.void_ratio, t.steps);
                friction_now = friction_deg;
                std::uint64_t steps = 0;
                if (preparation && !resumed && friction_deg == preparation->at("friction_deg").get<double>()) {
                  restore();
                  resumed = true;
                  dir.log(fmt::format("resumed the preparation ({}, μ_c = {:.3f}°) at step {}", resumed_phase,
                                      friction_deg, box.world.step_count()));
                  const PreparationResume at{resumed_phase, preparation->at("phase_start").get<std::uint64_t>()};
                  steps = box.compact(p.compaction, from_degrees(friction_deg), report, &at);
                } else {
                  box = make();
                  box.preparation_check = preparation_check;
                  steps = box.compact(p.compaction, from_degrees(friction_deg), report);
                }
                finished.push_back({friction_deg, box.void_ratio(), steps});
                return std::make_pair(box.void_ratio(), steps);
              },
              report);
          progress.end_line();
          compacted_s = wall_before + seconds_since(process_start);
          dir.log(compaction_log_line(st.compaction, p.compaction, box.world.step_count(), compacted_s,
                                      unbalanced_force_ratio(box.world)));
          // --- normal: the test friction, settled again at σn ----------------------
          // The spheres first put in the order of where they now are: the settling
          // then leaves every force fresh for the first record.
          st.order.sort(box.world);
          box.world.materials[0].friction_angle = p.material.material.friction_angle;
          box.world.update_materials();
        }
        searching = false;
        const std::uint64_t normal_steps = box.settle(p.compaction, "normal load", report, normal_start);
        progress.end_line();
        st.preparation_wall_s = wall_before + seconds_since(process_start);
        dir.log(fmt::format("normal load: settled at σn in {} steps, {:.1f} s; preparation {} steps, {:.1f} s",
                            normal_steps, st.preparation_wall_s - compacted_s, box.world.step_count(),
                            st.preparation_wall_s));
        box.preparation_check = nullptr;
        st.leaked_preparation = static_cast<std::int64_t>(box.leaked);
        box.world.save_state(dir.file("specimen.state"), p.state_note);
        dir.write_json(
            "specimen.state.json",
            {{"solid_volume", box.solid_volume}, {"leaked", st.leaked_preparation}, {"compaction", st.compaction}});
        // The saved specimen supersedes the preparation's checkpoint.
        std::filesystem::remove_all(dir.file("checkpoint"));
      }
      if (!p.geometry.gap_open_during_preparation) box.open_gap();
      box.world.particles.reset_displacement();
      st.h0 = box.height();
      st.e0 = box.void_ratio();
      st.step0 = box.world.step_count();
      st.time0 = box.world.time();
      // A packing tested as it is carries no contact forces before its first step:
      // no ratio (0 here, null in the summary).
      const Tensor3 stress = average_stress(box.world, box.enclosed_volume());
      const bool stressed = stress[1][1] != 0.0;
      st.lateral_stress_ratio = stressed ? stress[0][0] / stress[1][1] : 0.0;
      st.out_of_plane_stress_ratio = stressed ? stress[2][2] / stress[1][1] : 0.0;
      series.emplace(dir.file("series.csv"), kSeriesHeader);
    }
    World& world = box.world;
    const double d50 = p.geometry.d50;
    const auto ratio_text = [](double r) { return r != 0.0 ? fmt::format("{:.2f}", r) : std::string("n/a"); };
    dir.log(
        fmt::format("specimen: {} grains, e0 = {:.4f}, h0 = {:.3f} mm, σxx/σyy = {}, σzz/σyy = {}, R_n = {:.2f} "
                    "(h_g = {:.3g} m, s_g = {:.3g} m, α_g = {:.1f}°), {} grains left the box during preparation",
                    world.particles.size(), st.e0, 1e3 * st.h0, ratio_text(st.lateral_stress_ratio),
                    ratio_text(st.out_of_plane_stress_ratio), p.roughness, p.geometry.bottom.height,
                    p.geometry.bottom.spacing, p.geometry.bottom.inclination * kRadToDeg, st.leaked_preparation));

    // --- shear -----------------------------------------------------------------------
    world.controllers.clear();
    const StressServo servo = box.top_servo(p.normal_stress, p.servo_gain, p.servo_max_speed);
    world.controllers.push_back(servo);
    // The box speeds up linearly in time over the ramp (a sudden start would add the
    // specimen's inertia to T as a spurious early peak), then keeps its velocity.
    // The servo sets the top wall's normal velocity; the box carries it along x.
    const double ramp_time = 2.0 * p.ramp_displacement / p.velocity;
    const double time0 = st.time0;
    world.controllers.push_back([v = p.velocity, ramp_time, time0](World& w) {
      const double ramp = ramp_time > 0.0 ? std::min(1.0, (w.time() - time0 + w.time_step()) / ramp_time) : 1.0;
      for (std::size_t wall : {ShearBoxWall::left, ShearBoxWall::right, ShearBoxWall::top})
        w.walls[wall].velocity.x = ramp * v;
    });

    RunOutputs outputs(dir, p.outputs);
    if (checkpoint) outputs.from_json(checkpoint->at("outputs"));
    const double area = box.area();
    const auto start = std::chrono::steady_clock::now();
    const double shear_wall_before = st.shear_wall_s;  // s, by the processes before a resume
    auto last_checkpoint = start;
    const std::uint64_t resumed_at = world.step_count();
    for (;;) {
      const double u = box.shear_displacement();
      if (u >= st.next_record || u >= p.displacement) {
        const double n = box.normal_force(), t = box.shear_force();
        const double sigma_n = n / area;
        const double h = box.height();
        const double ev = (h - st.h0) / st.h0;
        const double inertial =
            p.velocity / h * d50 * std::sqrt(p.material.material.density / std::max(sigma_n, 1e-30));
        if (world.step_count() > st.step0) {
          const double error = std::abs(sigma_n / p.normal_stress - 1.0);
          if (error > kServoWarning && st.max_sigma_n_error <= kServoWarning)
            dir.log(
                fmt::format("warning: the top wall servo is {:.1f} % off σn at u_x = {:.3f} mm; lower the shear "
                            "rate (shear.inertial_number) or raise shear.servo_max_speed",
                            100.0 * error, 1e3 * u));
          st.max_sigma_n_error = std::max(st.max_sigma_n_error, error);
          st.sigma_n_error_sum += error;
          st.inertial_sum += inertial;
          ++st.record_count;
        }
        const double phi = std::atan2(t, n) * kRadToDeg;
        series->row(
            fmt::format("{},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{},{:.6e},{:."
                        "6e},{:.9e},{:.9e},{}",
                        world.step_count(), world.time(), u, n, t, phi, sigma_n, t / area, ev, h, box.void_ratio(),
                        coordination_number(world), st.leaked_shear, inertial, unbalanced_force_ratio(world),
                        world.walls[ShearBoxWall::bottom].force.x, -world.walls[ShearBoxWall::bottom].force.y,
                        world.particles.size()));
        outputs.record(world, u, phi / kRadToDeg, u >= p.displacement);
        while (st.next_record <= u) st.next_record += p.record_displacement;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double steps_per_s = static_cast<double>(world.step_count() - resumed_at) / std::max(elapsed, 1e-9);
        const double remaining = (p.displacement - u) / (p.velocity * world.time_step());  // steps
        progress("shear", fmt::format("u_x={:.3f} mm  φw={:.1f}°  σn={:.1f} kPa  εv={:+.3f} %  leaked={}  {:.0f} "
                                      "steps/s  ETA {:.0f} s",
                                      1e3 * u, phi, sigma_n / 1e3, 100.0 * ev, st.leaked_shear, steps_per_s,
                                      steps_per_s > 0 ? remaining / steps_per_s : 0.0));
        if (u >= p.displacement) break;
      }
      // Removing grains and sorting rebuild the contact table and with it every
      // force row: both come before a step, so that a record reads the forces of
      // the step before it.
      const std::uint64_t stage_steps = world.step_count() - st.step0;
      if (stage_steps > 0 && stage_steps % kLeakCheckSteps == 0)
        st.leaked_shear += static_cast<std::int64_t>(box.remove_leaked());
      st.order.keep(world, stage_steps);
      world.step();
      // A checkpoint between steps: resuming re-enters the loop at its top.
      const auto now = std::chrono::steady_clock::now();
      const bool due = (world.step_count() - st.step0) % p.checkpoint_steps == 0 ||
                       std::chrono::duration<double>(now - last_checkpoint).count() > 60.0 * p.checkpoint_minutes;
      if (due || interrupt_signal() != 0) {
        nlohmann::json driver = st;
        driver["stage"] = "shear";
        driver["solid_volume"] = box.solid_volume;
        driver["outputs"] = outputs.to_json();
        driver["shear_wall_s"] = shear_wall_before + seconds_since(start);
        write_checkpoint(dir, world, driver, series->bytes(), p.state_note);
        last_checkpoint = now;
        if (interrupt_signal() != 0)
          throw Interrupted(
              fmt::format("interrupted at step {} (u_x = {:.3f} mm); checkpoint written — continue "
                          "with `sandwall resume {}`",
                          world.step_count(), 1e3 * box.shear_displacement(), dir.path()));
      }
    }
    progress.end_line();
    series.reset();
    st.shear_wall_s = shear_wall_before + seconds_since(start);
    dir.log(fmt::format("shear: {} steps, {:.1f} s (spheres re-sorted {} times)", world.step_count() - st.step0,
                        st.shear_wall_s, st.order.sorts));

    // The analysis reads the recorded series, so a resumed run and an uninterrupted
    // one derive their numbers from the same digits.
    const WallShearResponse r =
        analyse_wall_shear(read_series_points(dir.file("series.csv")), p.residual_from, p.peak_window);
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(world.state_hash()));
    const auto records = static_cast<double>(std::max<std::int64_t>(st.record_count, 1));
    nlohmann::json summary = {
        {"scenario", "wall_shear"},
        {"sandwall_version", fmt::format("{} (commit {})", kVersion, kCommit)},
        {"spheres", world.particles.size()},
        {"box_m", {p.geometry.length, st.h0, p.geometry.width}},
        {"d50_m", d50},
        {"roughness_Rn", p.roughness},
        {"groove_type", p.groove_type},
        {"groove",
         {{"height_m", p.geometry.bottom.height},
          {"spacing_m", p.geometry.bottom.spacing},
          {"inclination_deg", p.geometry.bottom.inclination * kRadToDeg}}},
        {"normal_stress_kPa", p.normal_stress / 1e3},
        {"e0", st.e0},
        {"h0_m", st.h0},
        {"lateral_stress_ratio_start", ratio_or_null(st.lateral_stress_ratio)},
        {"out_of_plane_stress_ratio_start", ratio_or_null(st.out_of_plane_stress_ratio)},
        {"compaction", compaction_summary(st.compaction, st.from_saved_specimen, p.packing)},
        {"phi_w_max_deg", r.peak_friction * kRadToDeg},
        {"u_x_at_peak_mm", 1e3 * r.displacement_at_peak},
        {"phi_w_max_window_mm", 1e3 * r.peak_window},
        {"phi_w_max_raw_deg", r.raw_peak_friction * kRadToDeg},
        {"phi_w_res_deg", r.residual_friction * kRadToDeg},
        {"phi_w_res_range_deg", {r.residual_min * kRadToDeg, r.residual_max * kRadToDeg}},
        {"residual_from_mm", 1e3 * r.residual_from},
        {"eps_v_dilation_final_pct", 100.0 * r.final_volumetric_strain},
        {"leaked", st.leaked_shear},
        {"leaked_preparation", st.leaked_preparation},
        {"shear_velocity_m_per_s", p.velocity},
        {"inertial_number", st.inertial_sum / records},
        {"sigma_n_max_relative_error", st.max_sigma_n_error},
        {"sigma_n_mean_relative_error", st.sigma_n_error_sum / records},
        {"time_step_s", world.time_step()},
        {"time_step_fraction_of_critical", world.time_step() / world.critical_time_step()},
        {"preparation_steps", st.step0},
        {"shear_steps", world.step_count() - st.step0},
        {"preparation_wall_s", st.preparation_wall_s},
        {"shear_wall_s", st.shear_wall_s},
        {"sphere_order_sorts", st.order.sorts},
        {"final_displacement_mm", 1e3 * p.displacement},
        {"state_hash", hash},
        // Of this process's shear (a resumed run counts from its resume).
        {"particle_steps_per_s",
         static_cast<double>(world.step_count() - resumed_at) * static_cast<double>(world.particles.size()) /
             std::max(1e-9, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count())},
    };
    dir.write_json("summary.json", summary);
    std::filesystem::remove_all(dir.file("checkpoint"));  // finished: nothing left to resume
    if (options.plots) dir.log(run_plot_script("wall_shear.py", "'" + dir.path() + "'"));
    dir.log(
        fmt::format("φw,max = {:.1f}° at u_x = {:.2f} mm, φw,res = {:.1f}° (u_x ≥ {:.1f} mm), εv = {:+.2f} %, "
                    "{} grains leaked; results in {}/",
                    r.peak_friction * kRadToDeg, 1e3 * r.displacement_at_peak, r.residual_friction * kRadToDeg,
                    1e3 * r.residual_from, 100.0 * r.final_volumetric_strain, st.leaked_shear, dir.path()));
  } catch (const NumericalError& e) {
    if (box.world.particles.size() > 0) box.world.save_state(dir.file("failure.state"), p.state_note);
    dir.log(std::string("numerical failure: ") + e.what());
    throw;
  } catch (const Interrupted& e) {
    progress.end_line();
    dir.log(e.what());
    throw;
  }
  return dir.path();
}

// A cap on the settling at μ_c set at a resume gives the run a fresh run with the cap
// would have been only while no settling has gone past it: the one under way in the
// checkpoint, and every μ_c trial already finished (a settling that met its criterion
// after d steps is the same under any cap ≥ d, which is checked after the criterion).
void check_compaction_cap(const RunDirectory& dir, std::uint64_t cap, std::uint64_t growth_steps) {
  const std::string what = fmt::format("resume --set specimen.compaction_steps={}: ", cap);
  const std::optional<nlohmann::json> checkpoint = read_checkpoint(dir);
  if (!checkpoint || checkpoint->value("stage", std::string("shear")) != "preparation")
    throw InputError(what + dir.path() +
                     " has no checkpoint of its preparation (stopped before its first one, or its specimen is "
                     "prepared); the cap is for a settling at μ_c still under way in a checkpoint");
  const std::string phase = checkpoint->at("phase").get<std::string>();
  if (phase == "normal")
    throw InputError(what + "the settling at μ_c is over (the run stopped settling at σn with the test friction)");
  if (phase == "compaction") {
    const std::uint64_t done =
        checkpoint->at("step").get<std::uint64_t>() - checkpoint->at("phase_start").get<std::uint64_t>();
    if (cap <= done)
      throw InputError(what + fmt::format("the settling at μ_c has gone {} steps already; a cap above that ends it as "
                                          "a fresh run with the cap would (e.g. {})",
                                          done, done + 100));
  }
  for (const auto& trial : checkpoint->at("trials")) {
    const std::uint64_t settled = trial.at("steps").get<std::uint64_t>() - growth_steps;
    if (settled > cap)
      throw InputError(what + fmt::format("the finished trial at μ_c = {:.3f}° settled in {} steps; a cap below that "
                                          "would have ended it earlier",
                                          trial.at("friction_deg").get<double>(), settled));
  }
}

}  // namespace

ShearBox wall_shear_box(Config& config) { return make_box(read_params(config)); }

std::string run_wall_shear(Config& config, bool check_only, const WallShearOptions& options) {
  WallShearParams p = read_params(config);
  p.state_note = state_note(config.effective());
  p.outputs.state_note = p.state_note;
  p.resumed_note = p.state_note;
  // A packing's fit in the box (and its overlaps) is refused by `check` too.
  if (p.packing) make_box(p);
  if (check_only) return p.run.output;
  RunDirectory dir(p.run.output);
  dir.lock("run");
  dir.start_fresh(config.effective(), options.overwrite);
  WallShearOptions fresh = options;
  fresh.reuse_specimen = false;
  return execute(p, dir, fresh, false);
}

std::string resume_wall_shear(Config& config, const std::string& run_dir, const WallShearOptions& options,
                              const std::vector<std::string>& assignments) {
  WallShearParams p = read_params(config);
  p.state_note = state_note(config.effective());
  p.outputs.state_note = p.state_note;
  p.resumed_note = p.state_note;
  check_effective_file(run_dir, read_text_file(run_dir + "/config.effective.toml"), config.effective());
  RunDirectory dir(run_dir);
  dir.lock("resume");
  if (!assignments.empty()) {
    const std::string original_note = p.state_note;
    for (const std::string& a : assignments) {
      const std::string key = a.substr(0, a.find('='));
      if (std::find(kResumeSettable.begin(), kResumeSettable.end(), key) == kResumeSettable.end())
        throw InputError("resume --set " + a +
                         ": a resume continues the run as it was configured; only specimen.compaction_steps (a cap "
                         "on a settling still under way) may be set");
      config.set(a);
    }
    p = read_params(config);
    if (!p.compaction.compaction_steps)
      throw InputError("resume --set: specimen.compaction_steps applies only where the run compacts its specimen");
    check_compaction_cap(dir, *p.compaction.compaction_steps, p.placement.growth_steps);
    p.state_note = state_note(config.effective());
    p.outputs.state_note = p.state_note;
    p.resumed_note = original_note;
    // The run's record says what it ran with from here on.
    write_file_atomically(dir.file("config.effective.toml"), config.effective());
    for (const std::string& a : assignments) dir.log("resumed with " + a + " set (sandwall resume --set)");
  }
  WallShearOptions again = options;
  again.reuse_specimen = true;  // without a checkpoint, shear again from the saved specimen
  return execute(p, dir, again, true);
}

}  // namespace sandwall
