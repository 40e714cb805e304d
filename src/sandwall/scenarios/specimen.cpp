#include "sandwall/scenarios/specimen.hpp"

#include <fmt/core.h>

#include "sandwall/core/interrupt.hpp"
#include "sandwall/scenarios/servo_settling.hpp"
#if SANDWALL_HAVE_MPI
#include "sandwall/distributed/parted_world.hpp"
#endif

namespace sandwall {

// compact() and settle() on MPI ranks: the World cut into slabs for their steps and
// put together again at their end; nested, the outer one holds the parts.
class Specimen::Parting {
 public:
  explicit Parting(Specimen& s) : specimen_(s) {
#if SANDWALL_HAVE_MPI
    if (s.parted_ || !s.ranks || s.ranks->size() < 2) return;
    parts_ = std::make_unique<PartedWorld>(s.world, *s.ranks);
    s.parted_ = parts_.get();
#endif
  }
  Parting(const Parting&) = delete;
  Parting& operator=(const Parting&) = delete;
  // The whole again (collective), at the end of the steps; an error on the way ends
  // every rank instead, the World left a part.
  void end() {
#if SANDWALL_HAVE_MPI
    if (!parts_) return;
    parts_->unite();
    parts_.reset();
    specimen_.parted_ = nullptr;
#endif
  }
  ~Parting() {
#if SANDWALL_HAVE_MPI
    if (parts_) specimen_.parted_ = nullptr;
#endif
  }

 private:
  Specimen& specimen_;
#if SANDWALL_HAVE_MPI
  std::unique_ptr<PartedWorld> parts_;
#endif
};

void Specimen::on_whole(bool changes_rows, const std::function<void()>& f) {
#if SANDWALL_HAVE_MPI
  if (parted_) return parted_->on_whole(changes_rows, f);
#endif
  (void)changes_rows;
  f();
}

bool Specimen::on_any_rank(bool local) const {
#if SANDWALL_HAVE_MPI
  if (parted_) return parted_->ranks().any(local);
#endif
  return local;
}

void Specimen::check_preparation(const std::string& phase, std::uint64_t phase_start) {
  if (!preparation_check) return;
  // The ranks decide together: every one writes (its writer the files) or none.
  const bool stop = on_any_rank(interrupt_signal() != 0);
  if (!on_any_rank(stop || preparation_check->due())) return;
  on_whole(false, [&] { preparation_check->write(world, phase, phase_start, stop); });
}

std::uint64_t Specimen::settle(const CompactionParams& p, const std::string& stage, const ProgressReport& progress,
                               std::optional<std::uint64_t> phase_start, std::optional<std::uint64_t> end_after) {
  world.controllers.clear();
  hold_stress(p.stress, p.servo_gain, p.wall_max_speed);
  const std::uint64_t start = phase_start.value_or(world.step_count());
  Parting parting(*this);
  SettlingHooks hooks;
  hooks.stress_error = [&] {
    tidy();
    return stress_error(p.stress);
  };
  hooks.void_ratio = [&] { return void_ratio(); };
  hooks.error_name = stress_error_name();
  // A checkpoint only where the settling goes on: its resume steps on from here.
  if (preparation_check) hooks.going_on = [&] { check_preparation(stage, start); };
  hooks.progress_extra = [&] { return progress_numbers(); };
  const std::uint64_t steps = settle_under_servos(world, p, stage, progress, start, end_after, hooks);
  parting.end();
  world.controllers.clear();
  for (Wall& w : world.walls) w.velocity = {};
  return steps;
}

std::uint64_t Specimen::compact(const CompactionParams& p, double friction, const ProgressReport& progress,
                                const PreparationResume* resume) {
  world.materials[0].friction_angle = friction;
  world.update_materials();
  const double test_damping = world.settings.local_damping;
  if (p.local_damping) world.settings.local_damping = *p.local_damping;
  const std::string stage = fmt::format("compaction (μ_c = {:.2f}°)", to_degrees(friction));
  // A compaction stopped after its growth: the grains have their size.
  if (resume && resume->phase != "growth") growth.done = true;
  Parting parting(*this);
  if (!growth.done) {
    world.controllers.clear();
    if (servo_while_growing()) hold_stress(p.stress, p.servo_gain, p.wall_max_speed);
    const std::uint64_t growth_start = resume ? resume->phase_start : world.step_count();
    if (resume) {
      growth.progress = resume->growth_progress;
      growth.paused = resume->growth_paused;
      growth.waiting = resume->growth_waiting;
    }
    grow_grains(
        world, growth, growth_steps, 100,
        [&](std::uint64_t done) {
          tidy();
          check_preparation("growth", growth_start);
          if (progress && (done + growth.paused) % 5000 == 0) {
            const std::string numbers = progress_numbers();
            progress(stage, growing_line(growth, growth_steps, numbers.empty() ? numbers : "  " + numbers));
          }
        },
        growth_pause(world, growth_max_overlap), p.max_steps);
  }
  settle(p, stage, progress,
         resume && resume->phase != "growth" ? std::optional<std::uint64_t>(resume->phase_start) : std::nullopt,
         p.compaction_steps);
  parting.end();
  world.settings.local_damping = test_damping;
  return world.step_count();  // a compaction starts from the placed container, at step 0
}

nlohmann::json Specimen::preparation_record() const {
  return {{"solid_volume", solid_volume},
          {"growth_progress", growth.progress},
          {"growth_paused", growth.paused},
          {"growth_waiting", growth.waiting}};
}

void Specimen::restore_preparation_record(const nlohmann::json& record) { solid_volume = record.at("solid_volume"); }

}  // namespace sandwall
