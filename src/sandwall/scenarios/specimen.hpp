// Specimen: a container of grains as the one preparation sees it (preparation.hpp) —
// the triaxial cube, the shear box, and every container a new test brings. What a
// preparation does is written here once: the grains grow in place under the
// container's servo walls with the compaction friction μ_c, then settle until the
// servo walls hold their stress and the unbalanced force is small (docs/engine.md
// "Specimen preparation"). What differs between containers is what they implement:
// which walls hold the stress, the stress error they are judged by, the void ratio
// of the space they enclose, and their part of a preparation checkpoint.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/scenarios/grain_growth.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

class Communicator;
class PartedWorld;

// Where a specimen lies in its World's frame: its box and the test's size unit.
struct SpecimenFrame {
  Vec3 lower, upper;  // m
  std::array<bool, 3> periodic{false, false, false};
  double d50 = 0.0;  // m, the test's size unit (a cube's: its grains' d50 by mass)
};

class Specimen {
 public:
  virtual ~Specimen() = default;

  World world;
  double solid_volume = 0.0;  // m³, of the grains in the container
  GrainGrowth growth;         // the grains' growth still to come in compact()
  std::uint64_t growth_steps = PlacementSettings{}.growth_steps;
  std::optional<double> growth_max_overlap;  // PlacementSettings::growth_max_overlap
  // The preparation's checkpoints, looked at every 100 steps of the growth (phase
  // "growth") and of a settling (its progress name); none: no checkpoints. `due`:
  // whether one is due by the wall clock; `write`, where one is due on any rank or a
  // stop was asked for on one (`stop`), with the whole specimen's World and the step
  // at which the phase began (it throws after writing where `stop`).
  struct PreparationCheck {
    std::function<bool()> due;
    std::function<void(const World& whole, const std::string& phase, std::uint64_t phase_start, bool stop)> write;
  };
  std::optional<PreparationCheck> preparation_check;
  // The MPI ranks the preparation is decomposed over (docs/engine.md "Domain
  // decomposition"): with more than one, compact() and settle() step this rank's part
  // of `world`, and `world` is the whole specimen again when they return. None: one
  // process.
  const Communicator* ranks = nullptr;

  // -, of the space the container encloses.
  virtual double void_ratio() const = 0;
  // Grains that have left the container since it was placed (an open box leaks).
  virtual std::size_t leaked_grains() const { return 0; }
  // The specimen's box as its walls now stand.
  virtual SpecimenFrame frame() const = 0;

  // Compacts with friction `friction` (rad): the grains grow to their size, then
  // settle (CompactionParams::compaction_steps may end the settling early); returns
  // the World's step count, the steps since the container was placed. `resume`:
  // the World is a checkpoint of this compaction, which continues where it stopped.
  std::uint64_t compact(const CompactionParams& p, double friction, const ProgressReport& progress,
                        const PreparationResume* resume = nullptr);
  // Settling under the servo walls at the current friction until settled; returns
  // the steps taken. `phase_start`: the step a stopped settling began at (default:
  // now). `end_after`: the settling ends after this many steps, settled or not.
  std::uint64_t settle(const CompactionParams& p, const std::string& stage, const ProgressReport& progress,
                       std::optional<std::uint64_t> phase_start = std::nullopt,
                       std::optional<std::uint64_t> end_after = std::nullopt);

  // The container's part of a preparation checkpoint, and back from one.
  virtual nlohmann::json preparation_record() const;
  virtual void restore_preparation_record(const nlohmann::json& record);

 protected:
  Specimen() = default;
  Specimen(const Specimen&) = default;
  Specimen(Specimen&&) = default;
  Specimen& operator=(const Specimen&) = default;
  Specimen& operator=(Specimen&&) = default;

  // The servo controllers that hold `stress` on the container's loading walls.
  virtual void hold_stress(double stress, double gain, double max_speed) = 0;
  // Whether the walls hold the stress while the grains grow (else they stay where
  // they were placed until the settling).
  virtual bool servo_while_growing() const { return true; }
  // The worst relative error of a servo wall's stress from `stress`.
  virtual double stress_error(double stress) const = 0;
  // Its words in messages ("top stress error").
  virtual std::string stress_error_name() const = 0;
  // What the container tidies before every check of a growth or a settling (grains
  // that left an open box).
  virtual void tidy() {}
  // Numbers of the progress line besides the void ratio ("h=19.842 mm"), or "".
  virtual std::string progress_numbers() const { return {}; }

  // Runs `f` with `world` the whole specimen: at once in one process, put together
  // where the preparation steps a part; `changes_rows`: f may remove spheres, and
  // the whole is cut into slabs again after it. Collective on ranks.
  void on_whole(bool changes_rows, const std::function<void()>& f);
  // Whether `local` holds on any rank (in one process, `local`). Collective on ranks.
  bool on_any_rank(bool local) const;

 private:
  class Parting;
  PartedWorld* parted_ = nullptr;  // while compact() or settle() steps a part

  // A checkpoint where one is due (preparation_check).
  void check_preparation(const std::string& phase, std::uint64_t phase_start);
};

}  // namespace sandwall
