#include "sandwall/scenarios/specimen_test.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/core/error.hpp"
#include "sandwall/core/version.hpp"
#include "sandwall/distributed/communicator.hpp"
#include "sandwall/io/checkpoint.hpp"
#include "sandwall/io/output_rank.hpp"
#include "sandwall/io/plotting.hpp"
#include "sandwall/io/progress.hpp"
#include "sandwall/scenarios/specimen_record.hpp"

namespace sandwall {
namespace {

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
    throw InputError(what +
                     "the settling at μ_c is over (the run stopped settling at the test stress with the test "
                     "friction)");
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

OpenedRun open_specimen_run(Config& config, PreparationSettings& settings, const LabTestOptions& options,
                            const std::optional<std::string>& resume_dir, const std::vector<std::string>& assignments,
                            const std::function<void()>& reread, const std::function<void()>& check_packing) {
  settings.state_note = state_note(config.effective());
  settings.resumed_note = settings.state_note;
  // A packing's fit in the container (and its overlaps) is refused before a run starts.
  if (settings.packing) check_packing();
  RunDirectory dir = open_run_directory(config, settings.run.output, options.overwrite, resume_dir);
  if (!assignments.empty()) {
    const std::string original_note = settings.state_note;
    for (const std::string& a : assignments) {
      const std::string key = a.substr(0, a.find('='));
      if (std::find(kResumeSettable.begin(), kResumeSettable.end(), key) == kResumeSettable.end())
        throw InputError("resume --set " + a +
                         ": a resume continues the run as it was configured; only specimen.compaction_steps (a cap "
                         "on a settling still under way) may be set");
      config.set(a);
    }
    reread();
    if (!settings.compaction.compaction_steps)
      throw InputError("resume --set: specimen.compaction_steps applies only where the run compacts its specimen");
    check_compaction_cap(dir, *settings.compaction.compaction_steps, settings.placement.growth_steps);
    settings.state_note = state_note(config.effective());
    settings.resumed_note = original_note;
    // The run's record says what it ran with from here on.
    write_file_atomically(dir.file("config.effective.toml"), config.effective());
    for (const std::string& a : assignments) dir.log("resumed with " + a + " set (sandwall resume --set)");
  }
  OpenedRun opened{LabRun(std::move(dir), options, settings.run.progress_interval, settings.state_note), {}, {}};
  std::optional<nlohmann::json> checkpoint = resume_dir ? read_checkpoint(opened.lab.dir) : std::nullopt;
  // A checkpoint of the preparation (a long one: the paper's box takes hours) resumes
  // the preparation; one of the loading, the loading.
  if (checkpoint && checkpoint->value("stage", std::string("shear")) == "preparation")
    opened.preparation_checkpoint = std::move(checkpoint);
  else
    opened.loading_checkpoint = std::move(checkpoint);
  return opened;
}

std::string check_specimen_settings(Config& config, const PreparationSettings& settings,
                                    const PreparationTraits& traits, const std::function<void()>& check_packing) {
  if (settings.packing) check_packing();
  if (!settings.specimen_file.empty()) {
    check_specimen_file(settings.specimen_file, state_note(config.effective()), traits.specimen_keys);
    read_specimen_record(settings.specimen_file, traits.record_required);
  }
  return settings.run.output;
}

SpecimenTest::SpecimenTest(const TestRequest& r, PreparationSettings& settings, Specimen& specimen,
                           PreparationTraits traits, const std::function<void()>& reread,
                           const std::function<void()>& check_packing)
    : SpecimenTest(open_specimen_run(r.config, settings, r.options, r.resume_dir, r.assignments, reread, check_packing),
                   settings, specimen, std::move(traits)) {}

SpecimenTest::SpecimenTest(OpenedRun run, PreparationSettings& settings, Specimen& specimen, PreparationTraits traits)
    : LabTest(std::move(run.lab)),
      settings_(settings),
      specimen_(specimen),
      traits_(std::move(traits)),
      loading_checkpoint_(std::move(run.loading_checkpoint)) {
  // The preparation's checkpoints write through the test's own LabRun.
  checkpoints_.start(lab_, settings_.checkpoint_minutes, std::move(run.preparation_checkpoint));
  const std::string phase = checkpoints_.resumed_phase();
  if (loading_checkpoint_)
    resume_at("shear");
  else if (!phase.empty())
    resume_at(phase == "normal" ? "consolidate" : "compact");
}

void SpecimenTest::fresh_container() {
  place_fresh();
  specimen_.ranks = lab_.options.ranks;  // the preparation's steps on the test's ranks
  specimen_.preparation_check = Specimen::PreparationCheck{
      [this] { return checkpoints_.due(); },
      [this](const World& whole, const std::string& stage, std::uint64_t phase_start, bool stop) {
        nlohmann::json record = specimen_.preparation_record();
        record["compaction"] = prepared_.compaction;
        record["order"] = prepared_.order;
        checkpoints_.write(whole, stage, phase_start, record, stop);
      }};
}

void SpecimenTest::restore_preparation() {
  const nlohmann::json& j = checkpoints_.resumed();
  fresh_container();
  check_resumed_state(lab_.dir.path(), "the checkpoint", load_checkpoint_state(lab_.dir, j, specimen_.world),
                      settings_.resumed_note);
  specimen_.restore_preparation_record(j);
}

void SpecimenTest::restore_loading() {
  place_fresh();
  check_resumed_state(lab_.dir.path(), "the checkpoint",
                      load_checkpoint_state(lab_.dir, *loading_checkpoint_, specimen_.world), settings_.resumed_note);
  lab_.dir.log(fmt::format("resumed from checkpoint at step {}", specimen_.world.step_count()));
}

void SpecimenTest::place() {
  const RunDirectory& dir = lab_.dir;
  const std::string saved = lab_.specimen_to_load(settings_.specimen_file);
  start_ = std::chrono::steady_clock::now();
  if (!saved.empty()) {
    // Built with the same walls as the run that saved it. The state holds the
    // material and the walls' surfaces as they were; this run's configuration
    // decides them (e.g. a specimen reused with another friction).
    const bool by_key = saved == settings_.specimen_file;
    place_fresh();
    const World configured = std::move(specimen_.world);
    place_fresh();
    load_specimen(specimen_.world, configured, saved, by_key, traits_.specimen_keys, dir.path(), settings_.state_note);
    const std::optional<SpecimenRecord> record = read_specimen_record(saved, traits_.record_required);
    restore_sphere_order(prepared_.order, record, saved, dir);
    if (record) {
      specimen_.solid_volume = record->solid_volume;
      prepared_.leaked = record->leaked;
      prepared_.compaction = record->compaction;
      if (!by_key) prepared_.wall_s = record->preparation_wall_s;
    }
    // A run resumed from its own specimen is the run that prepared it (as far as its
    // record tells: a specimen of before the record counts as prepared elsewhere); a
    // specimen loaded by specimen.load was prepared elsewhere.
    prepared_.from_saved_specimen = by_key || !record;
    loaded_ = true;
    dir.log("loaded specimen " + saved);
  } else if (settings_.packing) {
    place_fresh();
    dir.log(packing_line());
    if (const std::string w = unread_header_warning(*settings_.packing); !w.empty()) dir.log(w);
    prepared_.order.sort(specimen_.world);
  } else {
    fresh_container();
    dir.log(placing_line());
    placed_ = true;
  }
}

void SpecimenTest::compact() {
  if (loaded_ || settings_.packing) return;  // prepared already, or a packing: consolidated as it is
  const ProgressReport report = lab_.report();
  const CompactionParams& p = settings_.compaction;
  // The first trial compacts the container `place` put there (a caller may have
  // changed it since); every later one a fresh placement.
  const bool placed = placed_;
  placed_ = false;
  if (lab_.options.ranks && lab_.options.ranks->size() > 1)
    lab_.dir.log(
        fmt::format("the preparation steps on {} ranks, each its slab of the specimen", lab_.options.ranks->size()));
  prepared_.compaction = checkpoints_.search(p, report, placed,
                                             {[&] { fresh_container(); }, [&] { restore_preparation(); },
                                              [&](double friction_deg, const PreparationResume* at) {
                                                const std::uint64_t steps =
                                                    specimen_.compact(p, from_degrees(friction_deg), report, at);
                                                return std::make_pair(specimen_.void_ratio(), steps);
                                              }});
  lab_.progress.end_line();
  compacted_s_ = checkpoints_.wall_s();
  lab_.dir.log(compaction_log_line(prepared_.compaction, p, specimen_.world.step_count(), compacted_s_,
                                   unbalanced_force_ratio(specimen_.world)));
}

void SpecimenTest::consolidate() {
  if (loaded_) return;
  const RunDirectory& dir = lab_.dir;
  const ProgressReport report = lab_.report();
  World& world = specimen_.world;
  specimen_.ranks = lab_.options.ranks;  // a container placed afresh has none
  if (settings_.packing) {
    // At the test stress with the test friction, or as it is.
    if (settings_.packing->consolidate) {
      const std::uint64_t steps = specimen_.settle(settings_.compaction, "consolidation", report);
      lab_.progress.end_line();
      dir.log(fmt::format("consolidated at {} in {} steps, {:.1f} s: e = {:.4f}", traits_.stress, steps,
                          seconds_since(start_), specimen_.void_ratio()));
    }
    prepared_.wall_s = seconds_since(start_);
    prepared_.compaction.void_ratio = specimen_.void_ratio();
  } else {
    const std::optional<std::uint64_t> settling_start =
        checkpoints_.resumed_settling(prepared_.compaction, prepared_.order);
    if (settling_start) {
      restore_preparation();
      dir.log(fmt::format("resumed the preparation ({}) at step {}", traits_.settling, world.step_count()));
    } else {
      // The test friction, settled again at the test stress. The spheres first put in
      // the order of where they now are: the settling then leaves every force fresh
      // for the first record.
      prepared_.order.sort(world);
      world.materials[0].friction_angle = settings_.material.friction_angle;
      world.update_materials();
    }
    checkpoints_.search_done();
    const std::uint64_t steps = specimen_.settle(settings_.compaction, traits_.settling, report, settling_start);
    lab_.progress.end_line();
    specimen_.preparation_check.reset();
    prepared_.wall_s = checkpoints_.wall_s();
    dir.log(fmt::format("{}: settled at {} in {} steps, {:.1f} s; preparation {} steps, {:.1f} s", traits_.settling,
                        traits_.stress, steps, prepared_.wall_s - compacted_s_, world.step_count(), prepared_.wall_s));
  }
  prepared_.leaked = static_cast<std::int64_t>(specimen_.leaked_grains());
  save_specimen();
  // The saved specimen supersedes the preparation's checkpoint.
  remove_checkpoint(dir);
}

void SpecimenTest::save_specimen() {
  if (writes_run_files()) specimen_.world.save_state(lab_.dir.file("specimen.state"), settings_.state_note);
  write_specimen_record(
      lab_.dir, {specimen_.solid_volume, prepared_.leaked, prepared_.compaction, prepared_.order, prepared_.wall_s});
}

nlohmann::json SpecimenTest::common_summary(const std::string& scenario, std::uint64_t loading_step0,
                                            double preparation_wall_s, double loading_wall_s,
                                            std::int64_t sorts) const {
  const World& world = specimen_.world;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(world.state_hash()));
  nlohmann::json summary = {{"scenario", scenario},
                            {"sandwall_version", fmt::format("{} (commit {})", kVersion, kCommit)},
                            {"spheres", world.particles.size()},
                            {"time_step_s", world.time_step()},
                            {"time_step_fraction_of_critical", world.time_step() / world.critical_time_step()},
                            {"preparation_steps", loading_step0},
                            {"shear_steps", world.step_count() - loading_step0},
                            {"preparation_wall_s", preparation_wall_s},
                            {"shear_wall_s", loading_wall_s},
                            {"sphere_order_sorts", sorts},
                            {"state_hash", hash}};
  // Spheres counts the clumps' members; grains counts a clump once.
  if (!world.clumps.empty()) {
    summary["grains"] = world.grain_count();
    summary["clumps"] = world.clumps.size();
  }
  return summary;
}

void SpecimenTest::write_summary(const nlohmann::json& summary, const std::string& plot_script) {
  // The checkpoint first: a run stopped between the two resumes from its specimen to
  // the same files; one stopped after has finished.
  remove_checkpoint(lab_.dir);
  lab_.dir.write_json("summary.json", summary);
  if (lab_.options.plots) lab_.dir.log(run_plot_script(plot_script, {lab_.dir.path()}).line);
}

}  // namespace sandwall
