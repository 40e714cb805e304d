#include "sandwall/scenarios/triaxial.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/analysis/triaxial_response.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/interrupt.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/output_rank.hpp"
#include "sandwall/io/plotting.hpp"
#include "sandwall/io/progress.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/cube_specimen.hpp"
#include "sandwall/scenarios/loading_stage.hpp"
#include "sandwall/scenarios/memory_estimate.hpp"
#include "sandwall/scenarios/preparation_checkpoint.hpp"
#include "sandwall/scenarios/saved_state.hpp"
#include "sandwall/scenarios/specimen_record.hpp"
#include "sandwall/scenarios/sphere_order.hpp"

namespace sandwall {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// A lateral stress this far (relative) from σc is worth a warning in the log.
constexpr double kServoWarning = 0.05;

// Everything the triaxial test reads from its configuration, defaults written once.
struct TriaxialParams {
  RunSettings run;
  Material material;
  GrainSettings grains;
  WorldSettings world;
  CompactionParams compaction;
  PlacementSettings placement;
  WallSurface wall_surface = kSmoothCubeWalls;
  std::optional<PackingSpecimen> packing;  // a packing to start from (skips preparation)
  std::string specimen_file;               // a saved specimen to start from (skips preparation)
  double confining_stress = 200e3;         // Pa, σc
  double strain_rate = 0.0;                // 1/s, axial
  double final_strain = 0.10;              // -
  double record_strain = 1e-4;             // -, between records
  double fine_record_strain = 1e-5;        // -, between records up to fine_until
  double fine_until = 5e-3;                // -
  double elastic_strain = 1e-3;            // -, E and ν fitted over ε1 ∈ [0, this]
  double dilatancy_window = 0.01;          // -
  double ramp_strain = 1e-4;               // -, ε1 over which the axial walls speed up to their rate
  std::uint64_t checkpoint_steps = 50000;  // shear steps between checkpoints
  double checkpoint_minutes = 10.0;        // wall-clock minutes between checkpoints
  std::string state_note;                  // stored with every state (saved_state.hpp)
};

// What a loaded specimen must share with the configuration that loads it: the grains
// and the seed that drew them, which also size the cube its walls are placed from
// (the state holds where they moved).
const KeySelection kSpecimenKeys{{"scenario", "grains.", "run.seed"}, {}};

TriaxialParams read_params(Config& c) {
  TriaxialParams p;
  c.choice("scenario", "triaxial", {"triaxial"});
  const std::string stem = std::filesystem::path(c.name()).stem().string();
  p.run = read_run(c, "runs/" + (stem.empty() ? std::string("triaxial") : stem));
  p.material = read_material(c, p.world);
  p.packing = read_packing_specimen(c, false);
  if (p.packing) {
    check_memory(c, "specimen.packing", static_cast<double>(p.packing->packing.centres.size()), 0.0);
  } else {
    p.grains = read_grains(c, 2.5e-3, 7.5e-3, 8000);
    check_memory(c, "grains.count", static_cast<double>(p.grains.count), 0.0);
  }
  read_time(c, p.world);
  p.world.threads = p.run.threads;

  p.confining_stress = c.real("triaxial.confining_stress", 200e3, Bounds::positive(), "Pa");
  // The cell's walls: smooth and without rolling resistance by default (paper §3).
  p.wall_surface = read_wall_surface(c, "triaxial.wall_", 0.0, false, "the cell's six walls");
  p.compaction = read_compaction(c, p.confining_stress, p.material.friction_angle, CompactionParams{}, !p.packing);
  if (!p.packing) {
    p.placement = read_placement(c, false);
    p.specimen_file = c.path("specimen.load");
  }
  if (!p.specimen_file.empty() && !std::filesystem::exists(p.specimen_file))
    c.fail("specimen.load", "'" + p.specimen_file + "' does not exist (a specimen.state of an earlier triaxial run)");

  // A packing's grains are the size unit of its test (packing_specimen.hpp).
  const double d50 = p.packing ? p.packing->d50 : p.grains.distribution.nominal_d50();
  const bool has_rate = c.has("triaxial.axial_strain_rate"), has_i = c.has("triaxial.inertial_number");
  if (has_rate && has_i)
    c.fail("triaxial.inertial_number", "give triaxial.axial_strain_rate or triaxial.inertial_number, not both");
  if (has_rate) {
    p.strain_rate = c.real("triaxial.axial_strain_rate", 0.1, Bounds::positive(), "1/s");
  } else {
    // I = ε̇·d50·√(ρ/p) at p = σc (docs/physics.md "Quasi-static control").
    const double inertial = c.real("triaxial.inertial_number", 1e-4, Bounds::positive(), "-");
    p.strain_rate = inertial / (d50 * std::sqrt(p.material.density / p.confining_stress));
  }
  p.final_strain = c.real("triaxial.final_axial_strain", 0.10, Bounds{0.0, 0.5, true, false}, "-");
  p.record_strain = c.real("triaxial.record_strain", 1e-4, Bounds::positive(), "-");
  p.fine_record_strain = c.real("triaxial.fine_record_strain", 1e-5, Bounds::positive(), "-");
  p.fine_until = c.real("triaxial.fine_until", 5e-3, Bounds::non_negative(), "-");
  p.elastic_strain = c.real("triaxial.elastic_strain", 1e-3, Bounds::positive(), "-");
  p.dilatancy_window = c.real("triaxial.dilatancy_window", 0.01, Bounds::positive(), "-");
  p.ramp_strain = c.real("triaxial.ramp_strain", 1e-4, Bounds::non_negative(),
                         "-, axial strain over which the walls speed up to the strain rate");
  p.checkpoint_steps = static_cast<std::uint64_t>(c.integer("checkpoint.every_steps", 50'000, 1, 1'000'000'000'000));
  p.checkpoint_minutes = c.real("checkpoint.every_minutes", 10.0, Bounds::positive(), "minutes of wall time");
  if (p.elastic_strain >= p.final_strain)
    c.fail("triaxial.elastic_strain", "must be smaller than triaxial.final_axial_strain");
  c.reject_unknown();
  return p;
}

// The inset of the inner measuring cube from every wall, in d50 (by mass): past the
// layer of a grain or two next to a flat wall that grains fill less densely.
constexpr double kInnerInset = 2.0;

// The shear stage's own state besides the World: what a checkpoint must hold for the
// stage to continue exactly where it stopped.
struct ShearState {
  double h0 = 0.0, v0 = 0.0;  // m, m³: height and volume when shearing began
  double e0 = 0.0;
  double e0_inner = 0.0;      // -, of the cube kInnerInset d50 inside the walls (0 in older checkpoints)
  double solid_volume = 0.0;  // m³, of the grains being sheared
  double next_record = 0.0;   // -, axial strain of the next record
  double max_sigma3_error = 0.0;
  double inertial_sum = 0.0;
  std::int64_t inertial_count = 0;
  std::uint64_t step0 = 0;  // World step at which shearing began
  double time0 = 0.0;       // s, World time at which shearing began (0 in older checkpoints: no ramp)
  CompactionResult compaction;
  bool from_saved_specimen = false;
  SphereOrder order;                // the spheres' spatial order while shearing
  double preparation_wall_s = 0.0;  // s of wall time the preparation took (0 for a loaded specimen)
  double shear_wall_s = 0.0;        // s of wall time of the shear up to the last checkpoint
};

// Checkpoints carry it as JSON, one field list for both directions (fields missing
// from an older checkpoint keep their defaults).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(ShearState, h0, v0, e0, e0_inner, solid_volume, next_record,
                                                max_sigma3_error, inertial_sum, inertial_count, step0, time0,
                                                compaction, from_saved_specimen, order, preparation_wall_s,
                                                shear_wall_s)

// The series names the sign of each strain: ε1 compression (shortening) positive, εv
// dilation positive, as in the wall shear test (docs/configuration.md "Signs").
const char* kSeriesHeader =
    "step,time_s,eps_1_compression,sigma1_Pa,sigma3_Pa,q_Pa,p_Pa,eps_v_dilation,void_ratio,"
    "coordination_number,unbalanced_force_ratio,inertial_number,sigma_x_Pa,sigma_z_Pa";

// The recorded curve, back in the analysis' convention (TriaxialPoint: both strains
// compression-positive).
std::vector<TriaxialPoint> read_series_points(const std::string& path) {
  std::vector<TriaxialPoint> points;
  for (const auto& v : read_csv_rows(path))
    if (v.size() >= 8) points.push_back({v[2], v[3], v[4], -v[7]});
  return points;
}

// The cell before preparation: the grains placed for their preparation, or the packing's.
CubeSpecimen make_cube(const TriaxialParams& p) {
  if (p.packing) return CubeSpecimen::from_packing(*p.packing, p.material, p.world, p.wall_surface);
  return CubeSpecimen::place(p.grains, p.material, p.world, p.placement, p.compaction.target_void_ratio.value_or(0.55),
                             p.run.seed, p.wall_surface);
}

// The compression: the loop's questions answered from the cell (loading_stage.hpp).
class Compression : public LoadingStage {
 public:
  Compression(const TriaxialParams& p, CubeSpecimen& specimen, ShearState& st, CsvSeries& series,
              const RunDirectory& dir)
      : p_(p),
        specimen_(specimen),
        st_(st),
        series_(series),
        dir_(dir),
        d50_(p.packing ? p.packing->d50 : p.grains.distribution.nominal_d50()) {}

  double measure() const override { return 1.0 - specimen_.size().y / st_.h0; }
  double final_measure() const override { return p_.final_strain; }
  double measure_per_step() const override { return p_.strain_rate; }
  bool record_due(double strain) const override { return strain >= st_.next_record; }

  std::string record(double strain, const std::function<const World&()>&) override {
    const World& world = specimen_.world;
    const double s1 = 0.5 * (specimen_.wall_stress(CubeWall::y_minus) + specimen_.wall_stress(CubeWall::y_plus));
    const double sx = 0.5 * (specimen_.wall_stress(CubeWall::x_minus) + specimen_.wall_stress(CubeWall::x_plus));
    const double sz = 0.5 * (specimen_.wall_stress(CubeWall::z_minus) + specimen_.wall_stress(CubeWall::z_plus));
    const double s3 = 0.5 * (sx + sz);
    const double mean = (s1 + 2.0 * s3) / 3.0;
    const double dilation = specimen_.volume() / st_.v0 - 1.0;  // εv, dilation positive
    const double inertial = p_.strain_rate * d50_ * std::sqrt(p_.material.density / std::max(mean, 1e-30));
    if (world.step_count() > st_.step0) {
      const double error = std::abs(s3 / p_.confining_stress - 1.0);
      if (error > kServoWarning && st_.max_sigma3_error <= kServoWarning)
        dir_.log(
            fmt::format("warning: the lateral servo is {:.1f} % off σc at ε1 = {:.4f}; lower the strain rate "
                        "(triaxial.inertial_number) or raise specimen.servo_gain",
                        100.0 * error, strain));
      st_.max_sigma3_error = std::max(st_.max_sigma3_error, error);
      st_.inertial_sum += inertial;
      ++st_.inertial_count;
    }
    series_.row(
        fmt::format("{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.6f},{:.6e},{:.6e},{:.9e},{:.9e}",
                    world.step_count(), world.time(), strain, s1, s3, s1 - s3, mean, dilation, specimen_.void_ratio(),
                    coordination_number(world), unbalanced_force_ratio(world), inertial, sx, sz));
    st_.next_record += strain < p_.fine_until ? p_.fine_record_strain : p_.record_strain;
    return fmt::format("ε1={:.4f}  σ1={:.1f} kPa  σ3={:.1f} kPa  εv={:+.4f}", strain, s1 / 1e3, s3 / 1e3, dilation);
  }

  void before_step(std::uint64_t stage_steps) override { st_.order.keep(specimen_.world, stage_steps); }
  bool upkeep_due(const World&, std::uint64_t stage_steps) const override {
    return SphereOrder::check_due(stage_steps);
  }

  nlohmann::json checkpoint_state(double wall_s) const override {
    nlohmann::json driver = st_;
    driver["shear_wall_s"] = wall_s;
    return driver;
  }

  std::string describe(double strain) const override { return fmt::format("ε1 = {:.4f}", strain); }

 private:
  const TriaxialParams& p_;
  CubeSpecimen& specimen_;
  ShearState& st_;
  CsvSeries& series_;
  const RunDirectory& dir_;
  double d50_;
};

}  // namespace

struct TriaxialTest::Impl {
  explicit Impl(TriaxialParams params) : p(std::move(params)) {}

  TriaxialParams p;
  CubeSpecimen specimen;
  ShearState st;
  std::optional<CsvSeries> series;
  bool resumed = false;  // from a checkpoint of the shear
  bool loaded = false;   // a saved specimen: prepared already
  bool placed = false;   // `specimen` is a fresh placement, not compacted yet
  std::chrono::steady_clock::time_point prepare_start;
  PreparationCheckpoints preparation;
  std::optional<nlohmann::json> resumed_preparation;  // of the preparation being resumed, until it starts
  double compacted_s = 0.0;                           // s of wall time to the end of the compaction

  // The cell's part of a preparation checkpoint.
  void preparation_check(const std::string& stage, std::uint64_t phase_start) {
    preparation.check(specimen.world, stage, phase_start,
                      {{"compaction", st.compaction},
                       {"order", st.order},
                       {"solid_volume", specimen.solid_volume},
                       {"growth_progress", specimen.growth.progress},
                       {"growth_paused", specimen.growth.paused},
                       {"growth_waiting", specimen.growth.waiting}});
  }

  // A cell to compact, its preparation checkpointed.
  void fresh_cube() {
    specimen = make_cube(p);
    specimen.preparation_check = [this](const std::string& stage, std::uint64_t start) {
      preparation_check(stage, start);
    };
  }

  // The cell of the preparation's checkpoint, as it was.
  void restore_preparation(const RunDirectory& dir) {
    const nlohmann::json& j = preparation.resumed();
    fresh_cube();
    check_resumed_state(dir.path(), "the checkpoint", load_checkpoint_state(dir, j, specimen.world), p.state_note);
    specimen.solid_volume = j.at("solid_volume");
  }

  LabRun open(Config& config, const LabTestOptions& options, const std::optional<std::string>& resume_dir);
};

// The run a test's stages share; a resume's checkpoint read in.
LabRun TriaxialTest::Impl::open(Config& config, const LabTestOptions& options,
                                const std::optional<std::string>& resume_dir) {
  Impl& impl = *this;
  p.state_note = state_note(config.effective());
  // A packing's fit in the box (and its overlaps) is refused before a run starts.
  if (p.packing) make_cube(p);
  LabRun lab(open_run_directory(config, p.run.output, options.overwrite, resume_dir), options, p.run.progress_interval,
             p.state_note);
  std::optional<nlohmann::json> j = resume_dir ? read_checkpoint(lab.dir) : std::nullopt;
  // A checkpoint of the preparation resumes the preparation; one of the shear, the shear.
  if (j && j->value("stage", std::string("shear")) == "preparation") impl.resumed_preparation.swap(j);
  if (j) {
    impl.st = j->get<ShearState>();
    impl.specimen = make_cube(p);
    check_resumed_state(lab.dir.path(), "the checkpoint", load_checkpoint_state(lab.dir, *j, impl.specimen.world),
                        p.state_note);
    // 0: a checkpoint of before 2026-12, without it.
    if (impl.st.solid_volume > 0.0) impl.specimen.solid_volume = impl.st.solid_volume;
    impl.series.emplace(resume_series(lab.dir.file("series.csv"), *j, kSeriesHeader));
    lab.dir.log(fmt::format("resumed from checkpoint at step {}", impl.specimen.world.step_count()));
    impl.resumed = true;
  }
  return lab;
}

TriaxialTest::TriaxialTest(Config& config, const LabTestOptions& options, const std::optional<std::string>& resume_dir)
    : TriaxialTest(std::make_unique<Impl>(read_params(config)), config, options, resume_dir) {}

TriaxialTest::TriaxialTest(std::unique_ptr<Impl> impl, Config& config, const LabTestOptions& options,
                           const std::optional<std::string>& resume_dir)
    : LabTest(impl->open(config, options, resume_dir)), impl_(std::move(impl)) {
  // The preparation's checkpoints write through the test's own LabRun.
  impl_->preparation.start(lab_, impl_->p.checkpoint_minutes, std::move(impl_->resumed_preparation));
  const std::string phase = impl_->preparation.resumed_phase();
  if (impl_->resumed)
    resume_at("shear");
  else if (!phase.empty())
    resume_at(phase == "normal" ? "consolidate" : "compact");
}

TriaxialTest::~TriaxialTest() = default;

World& TriaxialTest::world() { return impl_->specimen.world; }
CubeSpecimen& TriaxialTest::specimen() { return impl_->specimen; }

void TriaxialTest::place() {
  Impl& m = *impl_;
  const TriaxialParams& p = m.p;
  const RunDirectory& dir = lab_.dir;
  const std::string saved = lab_.specimen_to_load(p.specimen_file);
  m.prepare_start = std::chrono::steady_clock::now();
  if (!saved.empty()) {
    // Built with the same walls as the run that saved it; the material is this
    // run's configuration's (saved_state.hpp).
    const bool by_key = saved == p.specimen_file;
    m.specimen = make_cube(p);
    load_specimen(m.specimen.world, make_cube(p).world, saved, by_key, kSpecimenKeys, dir.path(), p.state_note);
    const std::optional<SpecimenRecord> record = read_specimen_record(saved, false);
    restore_sphere_order(m.st.order, record, saved, dir);
    // A run resumed from its own specimen is the run that prepared it (as far as its
    // record tells: a specimen of before the record counts as prepared elsewhere).
    m.st.from_saved_specimen = by_key || !record;
    if (record) {
      m.st.compaction = record->compaction;
      if (!by_key) m.st.preparation_wall_s = record->preparation_wall_s;
    }
    m.loaded = true;
    dir.log("loaded specimen " + saved);
  } else if (p.packing) {
    m.specimen = make_cube(p);
    dir.log(fmt::format("packing {}: {} grains, box {:.4g} × {:.4g} × {:.4g} m, e = {:.4f}", p.packing->packing.path,
                        m.specimen.world.particles.size(), m.specimen.size().x, m.specimen.size().y,
                        m.specimen.size().z, m.specimen.void_ratio()));
    if (const std::string w = unread_header_warning(*p.packing); !w.empty()) dir.log(w);
    m.st.order.sort(m.specimen.world);
  } else {
    dir.log(fmt::format("preparing {} grains ({}, d = {:.3g}–{:.3g} m) at σc = {:.0f} kPa", p.grains.count,
                        p.grains.distribution.describe(), p.grains.distribution.d_min(), p.grains.distribution.d_max(),
                        p.confining_stress / 1e3));
    m.fresh_cube();
    m.placed = true;
  }
}

void TriaxialTest::compact() {
  Impl& m = *impl_;
  const TriaxialParams& p = m.p;
  if (m.loaded || p.packing) return;  // prepared already, or a packing: consolidated as it is
  const ProgressReport report = lab_.report();
  // The first trial compacts the cell `place` put there (a caller may have changed
  // it since); every later one a fresh placement.
  const bool placed = m.placed;
  m.placed = false;
  m.st.compaction = m.preparation.search(p.compaction, report, placed,
                                         {[&] { m.fresh_cube(); }, [&] { m.restore_preparation(lab_.dir); },
                                          [&](double friction_deg, const PreparationResume* at) {
                                            const std::uint64_t steps = m.specimen.compact(
                                                p.compaction, from_degrees(friction_deg), report, at);
                                            return std::make_pair(m.specimen.void_ratio(), steps);
                                          }});
  lab_.progress.end_line();
  m.compacted_s = m.preparation.wall_s();
  lab_.dir.log(compaction_log_line(m.st.compaction, p.compaction, m.specimen.world.step_count(), m.compacted_s,
                                   unbalanced_force_ratio(m.specimen.world)));
}

void TriaxialTest::consolidate() {
  Impl& m = *impl_;
  const TriaxialParams& p = m.p;
  const RunDirectory& dir = lab_.dir;
  if (m.loaded) return;
  if (p.packing) {
    // At σc with the test friction, or as it is.
    if (p.packing->consolidate) {
      const std::uint64_t steps = m.specimen.settle(p.compaction, "consolidation", lab_.report());
      lab_.progress.end_line();
      dir.log(fmt::format("consolidated at σc in {} steps, {:.1f} s: e = {:.4f}", steps, seconds_since(m.prepare_start),
                          m.specimen.void_ratio()));
    }
    m.st.preparation_wall_s = seconds_since(m.prepare_start);
    m.st.compaction.void_ratio = m.specimen.void_ratio();
  } else {
    const std::optional<std::uint64_t> isotropic_start = m.preparation.resumed_settling(m.st.compaction, m.st.order);
    if (isotropic_start) {
      m.restore_preparation(dir);
      dir.log(fmt::format("resumed the preparation (isotropic) at step {}", m.specimen.world.step_count()));
    } else {
      // The test friction, settled again at σc. The spheres first put in the order of
      // where they now are: the settling then leaves every force fresh for the first record.
      m.st.order.sort(m.specimen.world);
      m.specimen.world.materials[0].friction_angle = p.material.friction_angle;
      m.specimen.world.update_materials();
    }
    World& world = m.specimen.world;
    m.preparation.search_done();
    const std::uint64_t isotropic_steps = m.specimen.settle(p.compaction, "isotropic", lab_.report(), isotropic_start);
    lab_.progress.end_line();
    m.specimen.preparation_check = nullptr;
    m.st.preparation_wall_s = m.preparation.wall_s();
    dir.log(fmt::format("isotropic: settled at σc in {} steps, {:.1f} s; preparation {} steps, {:.1f} s",
                        isotropic_steps, m.st.preparation_wall_s - m.compacted_s, world.step_count(),
                        m.st.preparation_wall_s));
  }
  if (writes_run_files()) m.specimen.world.save_state(dir.file("specimen.state"), p.state_note);
  write_specimen_record(
      dir, {m.specimen.world.particles.solid_volume(), 0, m.st.compaction, m.st.order, m.st.preparation_wall_s});
  // The saved specimen supersedes the preparation's checkpoint.
  remove_checkpoint(dir);
}

void TriaxialTest::shear() {
  Impl& m = *impl_;
  const TriaxialParams& p = m.p;
  CubeSpecimen& specimen = m.specimen;
  ShearState& st = m.st;
  World& world = specimen.world;
  if (!m.resumed) {
    // The void ratio while shearing counts the grains in the World, in its order:
    // the same bits whether the specimen was prepared here or loaded.
    specimen.solid_volume = world.particles.solid_volume();
    st.solid_volume = specimen.solid_volume;
    st.h0 = specimen.size().y;
    st.v0 = specimen.volume();
    st.e0 = specimen.void_ratio();
    st.step0 = world.step_count();
    st.time0 = world.time();
    m.series.emplace(lab_.dir.file("series.csv"), kSeriesHeader);
  }
  std::vector<double> diameters;
  for (double r : world.particles.radius) diameters.push_back(2.0 * r);
  const GrainSizeSummary grains = summarize(diameters);
  // The measuring cube needs a cube inside the walls: none in a specimen narrower than
  // 2·kInnerInset d50 (0: not measured, null in the summary).
  const Vec3 size = specimen.size();
  const bool has_inner = std::min({size.x, size.y, size.z}) > 2.0 * kInnerInset * grains.d50;
  if (!m.resumed) st.e0_inner = has_inner ? specimen.inner_void_ratio(kInnerInset * grains.d50) : 0.0;
  const std::string inner = has_inner ? fmt::format("{:.4f} {:g} d50 inside the walls", st.e0_inner, kInnerInset)
                                      : fmt::format(
                                            "not measured inside the walls: the specimen is narrower than "
                                            "{:g} d50",
                                            2.0 * kInnerInset);
  // Two d50s, each named: the grains' by mass (the sieve's, the summary's d50_m) and
  // the size unit of the inertial number (the distribution's nominal, or the packing's).
  const double rate_d50 = p.packing ? p.packing->d50 : p.grains.distribution.nominal_d50();
  lab_.dir.log(
      fmt::format("specimen: {} grains, d50 = {:.3g} m (by mass), U_c = {:.2f}, e0 = {:.4f} ({}), box {:.4g} "
                  "× {:.4g} × {:.4g} m; the inertial number's d50 = {:.3g} m ({})",
                  grains.count, grains.d50, grains.uniformity, st.e0, inner, size.x, size.y, size.z, rate_d50,
                  p.packing ? "the packing's, specimen.packing_d50" : "the distribution's nominal"));

  world.controllers.clear();
  for (std::size_t wall : {CubeWall::x_minus, CubeWall::x_plus, CubeWall::z_minus, CubeWall::z_plus})
    world.controllers.push_back(
        specimen.servo(wall, p.confining_stress, p.compaction.servo_gain, p.compaction.wall_max_speed));
  // The axial walls speed up linearly in time over the ramp: at full speed from the
  // first step, q would rise in stress-wave steps and the modulus fitted over the
  // first 0.1 % of strain depend on where a step falls.
  const double axial_speed = 0.5 * p.strain_rate * st.h0;  // m/s, each axial wall
  const double ramp_time = 2.0 * p.ramp_strain / p.strain_rate;
  world.controllers.push_back([axial_speed, ramp_time, time0 = st.time0](World& w) {
    const double ramp = ramp_time > 0.0 ? std::min(1.0, (w.time() - time0 + w.time_step()) / ramp_time) : 1.0;
    w.walls[CubeWall::y_minus].velocity = {0, ramp * axial_speed, 0};
    w.walls[CubeWall::y_plus].velocity = {0, -ramp * axial_speed, 0};
  });

  Compression compression(p, specimen, st, *m.series, lab_.dir);
  st.shear_wall_s = run_loading(lab_, world, compression, *m.series,
                                {st.step0, p.checkpoint_steps, p.checkpoint_minutes, st.shear_wall_s})
                        .wall_s;
  m.series.reset();
  lab_.dir.log(fmt::format("shear: {} steps, {:.1f} s (spheres re-sorted {} times)", world.step_count() - st.step0,
                           st.shear_wall_s, st.order.sorts));
}

void TriaxialTest::summarise() {
  // The summary is read from the run's files: the process that wrote them writes it.
  if (!writes_run_files()) return;
  Impl& m = *impl_;
  const TriaxialParams& p = m.p;
  const ShearState& st = m.st;
  const RunDirectory& dir = lab_.dir;
  const World& world = m.specimen.world;
  std::vector<double> diameters;
  for (double r : world.particles.radius) diameters.push_back(2.0 * r);
  const GrainSizeSummary grains = summarize(diameters);
  // The analysis reads the recorded series, so a resumed run and an uninterrupted
  // one derive their numbers from the same digits.
  const TriaxialResponse r =
      analyse_triaxial(read_series_points(dir.file("series.csv")), p.elastic_strain, p.dilatancy_window);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(world.state_hash()));
  nlohmann::json summary = {
      {"scenario", "triaxial"},
      {"sandwall_version", fmt::format("{} (commit {})", kVersion, kCommit)},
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
      {"e0", st.e0},
      {"e0_inner", st.e0_inner > 0.0 ? nlohmann::json(st.e0_inner) : nlohmann::json()},
      {"e0_inner_inset_d50", kInnerInset},
      {"compaction", compaction_summary(st.compaction, st.from_saved_specimen, p.packing)},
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
      {"inertial_number", st.inertial_count ? st.inertial_sum / static_cast<double>(st.inertial_count) : 0.0},
      {"sigma3_max_relative_error", st.max_sigma3_error},
      {"time_step_s", world.time_step()},
      {"time_step_fraction_of_critical", world.time_step() / world.critical_time_step()},
      {"preparation_steps", st.step0},
      {"shear_steps", world.step_count() - st.step0},
      {"preparation_wall_s", st.preparation_wall_s},
      {"shear_wall_s", st.shear_wall_s},
      {"sphere_order_sorts", st.order.sorts},
      {"final_axial_strain", p.final_strain},
      {"state_hash", hash},
  };
  // The checkpoint first: a run stopped between the two resumes from its specimen to
  // the same files; one stopped after has finished.
  remove_checkpoint(dir);
  dir.write_json("summary.json", summary);
  if (lab_.options.plots) dir.log(run_plot_script("triaxial.py", {dir.path()}).line);
  dir.log(fmt::format("E = {:.1f} MPa, ν = {:.3f}, φ_max = {:.1f}° at ε1 = {:.3f}, ψ = {:.1f}°; results in {}/",
                      r.young_modulus / 1e6, r.poisson_ratio, r.friction_angle_max * kRadToDeg, r.strain_at_peak,
                      r.dilatancy_angle * kRadToDeg, dir.path()));
}

CubeSpecimen triaxial_cube(Config& config) { return make_cube(read_params(config)); }

std::string run_triaxial(Config& config, bool check_only, const LabTestOptions& options) {
  if (check_only) {
    const TriaxialParams p = read_params(config);
    if (p.packing) make_cube(p);  // a packing's fit in the box (and its overlaps) is refused by `check` too
    // A saved specimen is verified as the run would: checksums, grains and box.
    if (!p.specimen_file.empty()) {
      check_specimen_file(p.specimen_file, state_note(config.effective()), kSpecimenKeys);
      read_specimen_record(p.specimen_file, false);
    }
    return p.run.output;
  }
  LabTestOptions fresh = options;
  fresh.reuse_specimen = false;
  return TriaxialTest(config, fresh).run();
}

std::string resume_triaxial(Config& config, const std::string& run_dir, const LabTestOptions& options) {
  LabTestOptions again = options;
  again.reuse_specimen = true;  // without a checkpoint, shear again from the saved specimen
  return TriaxialTest(config, again, run_dir).run();
}

}  // namespace sandwall
