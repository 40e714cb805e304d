#include "sandwall/scenarios/wall_shear.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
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
#include "sandwall/io/output_rank.hpp"
#include "sandwall/io/plotting.hpp"
#include "sandwall/io/progress.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/loading_stage.hpp"
#include "sandwall/scenarios/memory_estimate.hpp"
#include "sandwall/scenarios/preparation_checkpoint.hpp"
#include "sandwall/scenarios/run_outputs.hpp"
#include "sandwall/scenarios/saved_state.hpp"
#include "sandwall/scenarios/shear_box.hpp"
#include "sandwall/scenarios/specimen_record.hpp"
#include "sandwall/scenarios/sphere_order.hpp"

namespace sandwall {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// A normal stress this far (relative) from σn during shearing is worth a warning.
constexpr double kServoWarning = 0.05;
// The paper's box in d50 (100 × 20 × 5 mm at d50 = 0.5 mm): the default box; a 2D
// layer is one d50 thick.
constexpr double kPaperLengthD50 = 200.0;
constexpr double kPaperHeightD50 = 40.0;
constexpr double kPaperWidthD50 = 10.0;
constexpr double kLayerWidthD50 = 1.0;
// Steps between checks for grains that left the box.
constexpr std::uint64_t kLeakCheckSteps = 100;

// Everything the wall shear test reads from its configuration, defaults written once.
struct WallShearParams {
  RunSettings run;
  Material material;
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

// The key a box too large for the machine is blamed on: of the box's dimensions set
// in the configuration, the one furthest above its default (the paper's box); none
// set, the grain size.
std::string largest_box_key(const Config& c, const ShearBoxGeometry& g) {
  const std::array<std::pair<const char*, double>, 3> dimensions{
      {{"box.length_d50", g.length / (kPaperLengthD50 * g.d50)},
       {"box.height_d50", g.height / (kPaperHeightD50 * g.d50)},
       {"box.width_d50", g.width / ((g.planar ? kLayerWidthD50 : kPaperWidthD50) * g.d50)}}};
  std::string key = "grains.d_min";
  double largest = 0.0;
  for (const auto& [name, ratio] : dimensions)
    if (c.has(name) && ratio > largest) {
      key = name;
      largest = ratio;
    }
  return key;
}

WallShearParams read_params(Config& c) {
  WallShearParams p;
  const WallShearParams defaults;  // the getters' fallbacks: each default written once, above
  c.choice("scenario", "wall_shear", {"wall_shear"});
  const std::string stem = std::filesystem::path(c.name()).stem().string();
  p.run = read_run(c, "runs/" + (stem.empty() ? std::string("wall_shear") : stem));
  p.material = read_material(c, p.world);
  p.packing = read_packing_specimen(c, true);
  if (!p.packing) p.grains = read_grains(c, 0.25e-3, 0.75e-3, 0);
  read_time(c, p.world);
  p.world.threads = p.run.threads;
  // A packing's grains are the size unit of its test (packing_specimen.hpp).
  const double d50 = p.packing ? p.packing->d50 : p.grains.distribution.nominal_d50();
  const double d_max = p.packing ? p.packing->d_max : p.grains.distribution.d_max();

  ShearBoxGeometry& g = p.geometry;
  g.d50 = d50;
  // The 2D mode of Fig. 4A: one layer of grains moving in the x–y plane.
  g.planar = c.integer("box.dimensions", 3, 2, 3) == 2;
  p.world.planar = g.planar;
  if (g.planar && p.packing)
    c.fail("box.dimensions", "a 2D specimen is grown in the box; drop specimen.packing or set box.dimensions = 3");
  if (p.packing) {
    // The box is the packing's: its length, its height (the h of γ̇ = v/h) and its
    // periodic width.
    g.length = p.packing->packing.box.x;
    g.height = p.packing->packing.box.y;
    g.width = p.packing->packing.box.z;
  } else {
    g.length = d50 * c.real("box.length_d50", kPaperLengthD50, Bounds::positive(), "d50 (paper: 100 mm = 200·d50)");
    g.height = d50 * c.real("box.height_d50", kPaperHeightD50, Bounds::positive(), "d50 (paper: 20 mm = 40·d50)");
    g.width =
        g.planar
            ? d50 * c.real("box.width_d50", kLayerWidthD50, Bounds::positive(), "d50, the 2D layer's thickness")
            : d50 * c.real("box.width_d50", kPaperWidthD50, Bounds::positive(), "d50, periodic (paper: 5 mm = 10·d50)");
  }
  // The neighbour grid needs three cells across a periodic width (cells of
  // 2·R_max + skin; the skin defaults to a tenth of the mean radius ≈ d50/20).
  const double min_width = 3.0 * (d_max + (p.world.skin > 0.0 ? p.world.skin : 0.05 * d50));
  if (!g.planar && g.width < min_width)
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
  // Strips of at least 4 d50: each holds a few grains' columns under its servo.
  g.top_segments = static_cast<std::size_t>(
      c.integer("box.top_segments", 1, 1,
                std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(g.length / (4.0 * d50) + 1e-9)))));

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
  p.compaction = read_compaction(c, p.normal_stress, p.material.friction_angle, box_defaults, !p.packing);
  if (!p.packing) {
    // A layer of discs grows between fixed walls: under the servo its columns jam and
    // push the top wall up faster than the servo's speed limit lets it rise
    // (docs/engine.md "2D mode").
    PlacementSettings placement_defaults;
    placement_defaults.growth_top_wall_fixed = g.planar;
    p.placement = read_placement(c, true, placement_defaults);
    if (g.planar && p.placement.method != PlacementMethod::growth)
      c.fail("specimen.placement", "box.dimensions = 2: the layer of grains is placed by growth (\"growth\")");
    p.specimen_file = c.path("specimen.load");
  }
  if (!p.specimen_file.empty() &&
      (!std::filesystem::exists(p.specimen_file) || !std::filesystem::exists(p.specimen_file + ".json")))
    c.fail("specimen.load", "'" + p.specimen_file +
                                "' or its '.json' beside it does not exist (a specimen.state "
                                "of an earlier wall shear run)");
  // A dense layer of discs packs to e ≈ 0.22 (docs/engine.md "2D mode"), spheres to 0.55.
  g.estimated_void_ratio = p.compaction.target_void_ratio.value_or(g.planar ? 0.22 : 0.55);

  const bool has_v = c.has("shear.velocity"), has_i = c.has("shear.inertial_number");
  if (has_v && has_i) c.fail("shear.inertial_number", "give shear.velocity or shear.inertial_number, not both");
  if (has_v) {
    p.velocity = c.real("shear.velocity", 0.01, Bounds::positive(), "m/s");
  } else {
    // I = γ̇·d50·√(ρ/σn) with γ̇ = v/h, the box velocity over the specimen height
    // (docs/physics.md "Quasi-static control"; h from box.height_d50).
    const double inertial = c.real("shear.inertial_number", 1e-4, Bounds::positive(), "-, γ̇ = v/h");
    p.velocity = inertial * g.height / (d50 * std::sqrt(p.material.density / p.normal_stress));
  }
  p.displacement = c.real("shear.displacement", defaults.displacement, Bounds::positive(), "m, final u_x");
  g.travel = p.displacement;
  // The grains that fill the box, and the saw-tooth mesh (4 triangles a period)
  // over the box's length, its travel and the margins.
  check_memory(c, p.packing ? std::string("specimen.packing") : largest_box_key(c, g),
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

// The same series with φw taken on the bottom wall, atan(T_bottom/N_bottom): the
// interface's own friction. The box walls' T also carries the force the local damping
// takes from the grains moving with the box, and the inertia of the box's load as the
// shear starts (docs/engine.md "Shear box"); both vanish in a quasi-static test. Empty
// for a series written before the bottom wall's forces were recorded.
std::vector<WallShearPoint> read_bottom_wall_points(const std::string& path) {
  std::vector<WallShearPoint> points;
  for (const auto& v : read_csv_rows(path)) {
    if (v.size() < 17) return {};
    points.push_back({v[2], std::atan2(v[15], v[16]), v[8]});
  }
  return points;
}

// φw,max and φw,res on the bottom wall, or null without its forces in the series.
nlohmann::json bottom_wall_summary(const std::string& series_path, const WallShearParams& p) {
  const std::vector<WallShearPoint> points = read_bottom_wall_points(series_path);
  if (points.empty()) return nullptr;
  const WallShearResponse r = analyse_wall_shear(points, p.residual_from, p.peak_window);
  return {{"phi_w_max_deg", r.peak_friction * kRadToDeg},
          {"u_x_at_peak_mm", 1e3 * r.displacement_at_peak},
          {"phi_w_res_deg", r.residual_friction * kRadToDeg},
          {"phi_w_res_range_deg", {r.residual_min * kRadToDeg, r.residual_max * kRadToDeg}}};
}

// The box before preparation: the grains placed for their preparation, or the packing's.
ShearBox make_box(const WallShearParams& p) {
  return p.packing ? ShearBox::from_packing(p.geometry, *p.packing, p.material, p.world)
                   : ShearBox::place(p.geometry, p.grains, p.material, p.world, p.placement, p.run.seed);
}

// The shear: the loop's questions answered from the box (loading_stage.hpp).
class Shearing : public LoadingStage {
 public:
  Shearing(const WallShearParams& p, ShearBox& box, ShearState& st, CsvSeries& series, RunOutputs& outputs,
           const RunDirectory& dir)
      : p_(p), box_(box), st_(st), series_(series), outputs_(outputs), dir_(dir) {}

  double measure() const override { return box_.shear_displacement(); }
  double final_measure() const override { return p_.displacement; }
  double measure_per_step() const override { return p_.velocity; }
  bool record_due(double u) const override { return u >= st_.next_record; }

  std::string record(double u, const std::function<const World&()>& whole) override {
    const World& world = box_.world;
    const double area = box_.area();
    const double n = box_.normal_force(), t = box_.shear_force();
    const double sigma_n = n / area;
    const double h = box_.height();
    const double ev = (h - st_.h0) / st_.h0;
    const double inertial =
        p_.velocity / h * p_.geometry.d50 * std::sqrt(p_.material.density / std::max(sigma_n, 1e-30));
    if (world.step_count() > st_.step0) {
      const double error = std::abs(sigma_n / p_.normal_stress - 1.0);
      if (error > kServoWarning && st_.max_sigma_n_error <= kServoWarning)
        dir_.log(
            fmt::format("warning: the top wall servo is {:.1f} % off σn at u_x = {:.3f} mm; lower the shear "
                        "rate (shear.inertial_number) or raise shear.servo_max_speed",
                        100.0 * error, 1e3 * u));
      st_.max_sigma_n_error = std::max(st_.max_sigma_n_error, error);
      st_.sigma_n_error_sum += error;
      st_.inertial_sum += inertial;
      ++st_.record_count;
    }
    const double phi = std::atan2(t, n) * kRadToDeg;
    series_.row(fmt::format(
        "{},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{},{:.6e},{:."
        "6e},{:.9e},{:.9e},{}",
        world.step_count(), world.time(), u, n, t, phi, sigma_n, t / area, ev, h, box_.void_ratio(),
        coordination_number(world), st_.leaked_shear, inertial, unbalanced_force_ratio(world),
        world.walls[ShearBoxWall::bottom].force.x, -world.walls[ShearBoxWall::bottom].force.y, sphere_count(world)));
    outputs_.record(whole, u, phi / kRadToDeg, u >= p_.displacement);
    while (st_.next_record <= u) st_.next_record += p_.record_displacement;
    return fmt::format("u_x={:.3f} mm  φw={:.1f}°  σn={:.1f} kPa  εv={:+.3f} %  leaked={}", 1e3 * u, phi, sigma_n / 1e3,
                       100.0 * ev, st_.leaked_shear);
  }

  // Removing grains and sorting rebuild the contact table and with it every force row.
  void before_step(std::uint64_t stage_steps) override {
    if (stage_steps > 0 && stage_steps % kLeakCheckSteps == 0)
      st_.leaked_shear += static_cast<std::int64_t>(box_.remove_leaked());
    st_.order.keep(box_.world, stage_steps);
  }

  bool upkeep_due(const World& part, std::uint64_t stage_steps) const override {
    if (SphereOrder::check_due(stage_steps)) return true;
    return stage_steps > 0 && stage_steps % kLeakCheckSteps == 0 && box_.any_outside(part);
  }

  nlohmann::json checkpoint_state(double wall_s) const override {
    nlohmann::json driver = st_;
    driver["solid_volume"] = box_.solid_volume;
    driver["outputs"] = outputs_.to_json();
    driver["shear_wall_s"] = wall_s;
    return driver;
  }

  std::string describe(double u) const override { return fmt::format("u_x = {:.3f} mm", 1e3 * u); }

 private:
  const WallShearParams& p_;
  ShearBox& box_;
  ShearState& st_;
  CsvSeries& series_;
  RunOutputs& outputs_;
  const RunDirectory& dir_;
};

// The saved specimen's record: what the World state does not hold.
void write_specimen_meta(const RunDirectory& dir, const ShearBox& box, const ShearState& st) {
  write_specimen_record(dir, {box.solid_volume, st.leaked_preparation, st.compaction, st.order, st.preparation_wall_s});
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
  // A trial whose growth waited for its walls (specimen.growth_max_overlap) counts the
  // waits as settling here: for it the check is conservative.
  for (const auto& trial : checkpoint->at("trials")) {
    const std::uint64_t settled = trial.at("steps").get<std::uint64_t>() - growth_steps;
    if (settled > cap)
      throw InputError(what + fmt::format("the finished trial at μ_c = {:.3f}° settled in {} steps; a cap below that "
                                          "would have ended it earlier",
                                          trial.at("friction_deg").get<double>(), settled));
  }
}

}  // namespace

struct WallShearTest::Impl {
  explicit Impl(WallShearParams params) : p(std::move(params)) {}

  WallShearParams p;
  LabRun* lab = nullptr;  // the test's own (set once it is constructed)
  ShearBox box;
  ShearState st;
  std::optional<CsvSeries> series;
  std::optional<nlohmann::json> checkpoint;           // of the shear being resumed
  std::optional<nlohmann::json> resumed_preparation;  // of the preparation being resumed, until it starts
  bool loaded = false;                                // a saved specimen: prepared already
  bool placed = false;                                // `box` is a fresh placement, not compacted yet
  std::chrono::steady_clock::time_point process_start = std::chrono::steady_clock::now();
  PreparationCheckpoints preparation;
  double compacted_s = 0.0;
  LoadingResult shearing;

  // The box's part of a preparation checkpoint.
  void preparation_check(const std::string& stage, std::uint64_t phase_start) {
    preparation.check(box.world, stage, phase_start,
                      {{"compaction", st.compaction},
                       {"order", st.order},
                       {"leaked", box.leaked},
                       {"solid_volume", box.solid_volume},
                       {"growth_progress", box.growth.progress},
                       {"growth_paused", box.growth.paused},
                       {"growth_waiting", box.growth.waiting}});
  }

  // A box to compact, its preparation checkpointed.
  void fresh_box() {
    box = make_box(p);
    box.preparation_check = [this](const std::string& stage, std::uint64_t start) { preparation_check(stage, start); };
  }

  // The box of the preparation's checkpoint, as it was.
  void restore_preparation() {
    const nlohmann::json& j = preparation.resumed();
    box = make_box(p);
    check_resumed_state(lab->dir.path(), "the checkpoint", load_checkpoint_state(lab->dir, j, box.world),
                        p.resumed_note);
    box.leaked = j.at("leaked").get<std::size_t>();
    box.solid_volume = j.at("solid_volume");
    box.preparation_check = [this](const std::string& stage, std::uint64_t start) { preparation_check(stage, start); };
  }

  LabRun open(Config& config, const LabTestOptions& options, const std::optional<std::string>& resume_dir,
              const std::vector<std::string>& assignments);
};

// The run a test's stages share; a resume's checkpoint and `assignments` read in.
LabRun WallShearTest::Impl::open(Config& config, const LabTestOptions& options,
                                 const std::optional<std::string>& resume_dir,
                                 const std::vector<std::string>& assignments) {
  Impl& m = *this;
  p.state_note = state_note(config.effective());
  p.outputs.state_note = p.state_note;
  p.resumed_note = p.state_note;
  // A packing's fit in the box (and its overlaps) is refused before a run starts.
  if (p.packing) make_box(p);
  RunDirectory dir = open_run_directory(config, p.run.output, options.overwrite, resume_dir);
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
  LabRun lab(std::move(dir), options, p.run.progress_interval, p.state_note);
  m.checkpoint = resume_dir ? read_checkpoint(lab.dir) : std::nullopt;
  // A checkpoint of the preparation (a long one: the paper's box takes hours) resumes
  // the preparation; one of the shear, the shear.
  if (m.checkpoint && m.checkpoint->value("stage", std::string("shear")) == "preparation")
    m.resumed_preparation.swap(m.checkpoint);
  if (m.checkpoint) {
    m.st = m.checkpoint->get<ShearState>();
    m.box = make_box(p);
    check_resumed_state(lab.dir.path(), "the checkpoint", load_checkpoint_state(lab.dir, *m.checkpoint, m.box.world),
                        p.resumed_note);
    m.box.solid_volume = m.checkpoint->at("solid_volume");
    m.series.emplace(resume_series(lab.dir.file("series.csv"), *m.checkpoint, kSeriesHeader));
    lab.dir.log(fmt::format("resumed from checkpoint at step {}", m.box.world.step_count()));
  }
  return lab;
}

WallShearTest::WallShearTest(Config& config, const LabTestOptions& options,
                             const std::optional<std::string>& resume_dir, const std::vector<std::string>& assignments)
    : WallShearTest(std::make_unique<Impl>(read_params(config)), config, options, resume_dir, assignments) {}

WallShearTest::WallShearTest(std::unique_ptr<Impl> impl, Config& config, const LabTestOptions& options,
                             const std::optional<std::string>& resume_dir, const std::vector<std::string>& assignments)
    : LabTest(impl->open(config, options, resume_dir, assignments)), impl_(std::move(impl)) {
  impl_->lab = &lab_;
  // The preparation's checkpoints write through the test's own LabRun.
  impl_->preparation.start(lab_, impl_->p.checkpoint_minutes, std::move(impl_->resumed_preparation));
  const std::string phase = impl_->preparation.resumed_phase();
  if (impl_->checkpoint)
    resume_at("shear");
  else if (!phase.empty())
    resume_at(phase == "normal" ? "consolidate" : "compact");
}

WallShearTest::~WallShearTest() = default;

World& WallShearTest::world() { return impl_->box.world; }
ShearBox& WallShearTest::box() { return impl_->box; }

void WallShearTest::place() {
  Impl& m = *impl_;
  const WallShearParams& p = m.p;
  const RunDirectory& dir = lab_.dir;
  const std::string saved = lab_.specimen_to_load(p.specimen_file);
  if (!saved.empty()) {
    // Built with the same walls as the run that saved it. The state holds the
    // material and the walls' surfaces as they were; this run's configuration
    // decides them (e.g. a specimen reused with another friction). The solid
    // volume is the specimen's own (its JSON).
    const bool by_key = saved == p.specimen_file;
    m.box = make_box(p);
    load_specimen(m.box.world, make_box(p).world, saved, by_key, kSpecimenKeys, dir.path(), p.state_note);
    const SpecimenRecord record = *read_specimen_record(saved, true);
    m.box.solid_volume = record.solid_volume;
    m.st.leaked_preparation = record.leaked;
    m.st.compaction = record.compaction;
    restore_sphere_order(m.st.order, record, saved, dir);
    // A run resumed from its own specimen is the run that prepared it; a specimen
    // loaded by specimen.load was prepared elsewhere.
    m.st.from_saved_specimen = by_key;
    if (!by_key) m.st.preparation_wall_s = record.preparation_wall_s;
    m.loaded = true;
    dir.log("loaded specimen " + saved);
  } else if (p.packing) {
    m.box = make_box(p);
    dir.log(
        fmt::format("packing {}: {} grains, d50 = {:.4g} m (the size unit of the box, the grooves and I: {}), "
                    "box {:.4g} × {:.4g} × {:.4g} m, e = {:.4f}",
                    p.packing->packing.path, m.box.world.particles.size(), p.geometry.d50, p.packing->d50_source,
                    p.geometry.length, m.box.height(), p.geometry.width, m.box.void_ratio()));
    if (const std::string w = unread_header_warning(*p.packing); !w.empty()) dir.log(w);
    if (p.packing->drop_outside)
      dir.log(
          fmt::format("packing: {} grains reaching through a side wall or the top left out "
                      "(specimen.packing_drop_outside)",
                      m.box.dropped));
    m.st.order.sort(m.box.world);
  } else {
    dir.log(
        fmt::format("preparing the specimen ({}, d = {:.3g}–{:.3g} m) in a box {:.4g} × {:.4g} × {:.4g} m "
                    "at σn = {:.0f} kPa",
                    p.grains.distribution.describe(), p.grains.distribution.d_min(), p.grains.distribution.d_max(),
                    p.geometry.length, p.geometry.height, p.geometry.width, p.normal_stress / 1e3));
    m.fresh_box();
    m.placed = true;
  }
}

void WallShearTest::compact() {
  Impl& m = *impl_;
  const WallShearParams& p = m.p;
  if (m.loaded || p.packing) return;  // prepared already, or a packing: consolidated as it is
  const ProgressReport report = lab_.report();
  // The first trial compacts the box `place` put there (a caller may have changed it
  // since); every later one a fresh placement.
  const bool placed = m.placed;
  m.placed = false;
  m.st.compaction = m.preparation.search(p.compaction, report, placed,
                                         {[&] { m.fresh_box(); }, [&] { m.restore_preparation(); },
                                          [&](double friction_deg, const PreparationResume* at) {
                                            const std::uint64_t steps =
                                                m.box.compact(p.compaction, from_degrees(friction_deg), report, at);
                                            return std::make_pair(m.box.void_ratio(), steps);
                                          }});
  lab_.progress.end_line();
  m.compacted_s = m.preparation.wall_s();
  lab_.dir.log(compaction_log_line(m.st.compaction, p.compaction, m.box.world.step_count(), m.compacted_s,
                                   unbalanced_force_ratio(m.box.world)));
}

void WallShearTest::consolidate() {
  Impl& m = *impl_;
  const WallShearParams& p = m.p;
  const RunDirectory& dir = lab_.dir;
  if (m.loaded) return;
  const ProgressReport report = lab_.report();
  if (p.packing) {
    // At σn with the test friction, or as it is.
    if (p.packing->consolidate) {
      const std::uint64_t steps = m.box.settle(p.compaction, "consolidation", report);
      lab_.progress.end_line();
      dir.log(fmt::format("consolidated at σn in {} steps, {:.1f} s: e = {:.4f}", steps, seconds_since(m.process_start),
                          m.box.void_ratio()));
    }
    m.st.preparation_wall_s = seconds_since(m.process_start);
    m.st.compaction.void_ratio = m.box.void_ratio();
    m.st.leaked_preparation = static_cast<std::int64_t>(m.box.leaked);
    if (writes_run_files()) m.box.world.save_state(dir.file("specimen.state"), p.state_note);
    write_specimen_meta(dir, m.box, m.st);
    return;
  }
  const std::optional<std::uint64_t> normal_start = m.preparation.resumed_settling(m.st.compaction, m.st.order);
  if (normal_start) {
    m.restore_preparation();
    dir.log(fmt::format("resumed the preparation (normal load) at step {}", m.box.world.step_count()));
  } else {
    // The test friction, settled again at σn. The spheres first put in the order of
    // where they now are: the settling then leaves every force fresh for the first record.
    m.st.order.sort(m.box.world);
    m.box.world.materials[0].friction_angle = p.material.friction_angle;
    m.box.world.update_materials();
  }
  m.preparation.search_done();
  const std::uint64_t normal_steps = m.box.settle(p.compaction, "normal load", report, normal_start);
  lab_.progress.end_line();
  m.st.preparation_wall_s = m.preparation.wall_s();
  dir.log(fmt::format("normal load: settled at σn in {} steps, {:.1f} s; preparation {} steps, {:.1f} s", normal_steps,
                      m.st.preparation_wall_s - m.compacted_s, m.box.world.step_count(), m.st.preparation_wall_s));
  m.box.preparation_check = nullptr;
  m.st.leaked_preparation = static_cast<std::int64_t>(m.box.leaked);
  if (writes_run_files()) m.box.world.save_state(dir.file("specimen.state"), p.state_note);
  write_specimen_meta(dir, m.box, m.st);
  // The saved specimen supersedes the preparation's checkpoint.
  remove_checkpoint(dir);
}

void WallShearTest::shear() {
  Impl& m = *impl_;
  const WallShearParams& p = m.p;
  ShearBox& box = m.box;
  ShearState& st = m.st;
  World& world = box.world;
  if (!m.checkpoint) {
    if (!p.geometry.gap_open_during_preparation) box.open_gap();
    world.particles.reset_displacement();
    st.h0 = box.height();
    st.e0 = box.void_ratio();
    st.step0 = world.step_count();
    st.time0 = world.time();
    // A packing tested as it is carries no contact forces before its first step:
    // no ratio (0 here, null in the summary).
    const Tensor3 stress = average_stress(world, box.enclosed_volume());
    const bool stressed = stress[1][1] != 0.0;
    st.lateral_stress_ratio = stressed ? stress[0][0] / stress[1][1] : 0.0;
    // In plane motion σzz is the constraint's, not the sand's: no ratio either.
    st.out_of_plane_stress_ratio = stressed && !p.geometry.planar ? stress[2][2] / stress[1][1] : 0.0;
    m.series.emplace(lab_.dir.file("series.csv"), kSeriesHeader);
  }
  const auto ratio_text = [](double r) { return r != 0.0 ? fmt::format("{:.2f}", r) : std::string("n/a"); };
  lab_.dir.log(
      fmt::format("specimen: {} grains{}, e0 = {:.4f}, h0 = {:.3f} mm, σxx/σyy = {}, σzz/σyy = {}, R_n = {:.2f} "
                  "(h_g = {:.3g} m, s_g = {:.3g} m, α_g = {:.1f}°), {} grains left the box during preparation",
                  world.particles.size(), m.checkpoint ? " in the box now (resumed shear)" : "", st.e0, 1e3 * st.h0,
                  ratio_text(st.lateral_stress_ratio), ratio_text(st.out_of_plane_stress_ratio), p.roughness,
                  p.geometry.bottom.height, p.geometry.bottom.spacing, p.geometry.bottom.inclination * kRadToDeg,
                  st.leaked_preparation));

  world.controllers.clear();
  for (const StressServo& servo : box.top_servos(p.normal_stress, p.servo_gain, p.servo_max_speed))
    world.controllers.push_back(servo);
  // The box speeds up linearly in time over the ramp (a sudden start would add the
  // specimen's inertia to T as a spurious early peak), then keeps its velocity.
  // The servo sets the top wall's normal velocity; the box carries it along x.
  const double ramp_time = 2.0 * p.ramp_displacement / p.velocity;
  world.controllers.push_back([v = p.velocity, ramp_time, time0 = st.time0, tops = p.geometry.top_segments](World& w) {
    const double ramp = ramp_time > 0.0 ? std::min(1.0, (w.time() - time0 + w.time_step()) / ramp_time) : 1.0;
    w.walls[ShearBoxWall::left].velocity.x = ramp * v;
    w.walls[ShearBoxWall::right].velocity.x = ramp * v;
    for (std::size_t k = 0; k < tops; ++k) w.walls[ShearBoxWall::top + k].velocity.x = ramp * v;
  });

  RunOutputs outputs(lab_.dir, p.outputs);
  if (m.checkpoint) outputs.from_json(m.checkpoint->at("outputs"));
  Shearing shearing(p, box, st, *m.series, outputs, lab_.dir);
  m.shearing = run_loading(lab_, world, shearing, *m.series,
                           {st.step0, p.checkpoint_steps, p.checkpoint_minutes, st.shear_wall_s});
  m.series.reset();
  st.shear_wall_s = m.shearing.wall_s;
  lab_.dir.log(fmt::format("shear: {} steps, {:.1f} s (spheres re-sorted {} times)", world.step_count() - st.step0,
                           st.shear_wall_s, st.order.sorts));
}

void WallShearTest::summarise() {
  // The summary is read from the run's files: the process that wrote them writes it.
  if (!writes_run_files()) return;
  const Impl& m = *impl_;
  const WallShearParams& p = m.p;
  const ShearState& st = m.st;
  const RunDirectory& dir = lab_.dir;
  const World& world = m.box.world;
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
      {"d50_m", p.geometry.d50},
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
      {"bottom_wall", bottom_wall_summary(dir.file("series.csv"), p)},
      {"eps_v_dilation_final_pct", 100.0 * r.final_volumetric_strain},
      // εv is Δh over h0 measured from the valley floor of the grooves; over the height
      // from the mean groove line (h0 − h_g/2, as YADE scripts measure it) the same Δh
      // is this much larger (docs/configuration.md "Wall shear outputs").
      {"eps_v_dilation_final_pct_from_mean_groove_line",
       100.0 * r.final_volumetric_strain * st.h0 / (st.h0 - 0.5 * p.geometry.bottom.height)},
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
      {"particle_steps_per_s", static_cast<double>(m.shearing.process_steps) *
                                   static_cast<double>(world.particles.size()) /
                                   std::max(1e-9, m.shearing.process_seconds)},
  };
  // The checkpoint first: a run stopped between the two resumes from its specimen to
  // the same files; one stopped after has finished.
  remove_checkpoint(dir);
  dir.write_json("summary.json", summary);
  if (lab_.options.plots) dir.log(run_plot_script("wall_shear.py", {dir.path()}).line);
  const nlohmann::json& bottom = summary["bottom_wall"];
  const std::string on_bottom =
      bottom.is_null() ? std::string()
                       : fmt::format(" (on the bottom wall {:.1f}° and {:.1f}°)", bottom["phi_w_max_deg"].get<double>(),
                                     bottom["phi_w_res_deg"].get<double>());
  dir.log(
      fmt::format("φw,max = {:.1f}° at u_x = {:.2f} mm, φw,res = {:.1f}° (u_x ≥ {:.1f} mm){}, εv = {:+.2f} %, "
                  "{} grains leaked; results in {}/",
                  r.peak_friction * kRadToDeg, 1e3 * r.displacement_at_peak, r.residual_friction * kRadToDeg,
                  1e3 * r.residual_from, on_bottom, 100.0 * r.final_volumetric_strain, st.leaked_shear, dir.path()));
}

ShearBox wall_shear_box(Config& config) { return make_box(read_params(config)); }

std::string run_wall_shear(Config& config, bool check_only, const LabTestOptions& options) {
  if (check_only) {
    const WallShearParams p = read_params(config);
    if (p.packing) make_box(p);  // a packing's fit in the box (and its overlaps) is refused by `check` too
    // A saved specimen is verified as the run would: checksums, grains and box.
    if (!p.specimen_file.empty()) {
      check_specimen_file(p.specimen_file, state_note(config.effective()), kSpecimenKeys);
      read_specimen_record(p.specimen_file, true);
    }
    return p.run.output;
  }
  LabTestOptions fresh = options;
  fresh.reuse_specimen = false;
  return WallShearTest(config, fresh).run();
}

std::string resume_wall_shear(Config& config, const std::string& run_dir, const LabTestOptions& options,
                              const std::vector<std::string>& assignments) {
  LabTestOptions again = options;
  again.reuse_specimen = true;  // without a checkpoint, shear again from the saved specimen
  return WallShearTest(config, again, run_dir, assignments).run();
}

}  // namespace sandwall
