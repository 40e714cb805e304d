// The one record/progress/checkpoint loop of a test's loading (lab_test.hpp, stage
// "shear"): the World stepped under the controllers the test installed until its
// loading measure (ε1 of the triaxial test, u_x of the wall shear) reaches its final
// value —
//   a record at the top of the loop whenever one is due (and at the end): the
//     series row from the forces of the step before, the progress line;
//   before every step, the test's upkeep (grains that left, the spheres' order):
//     anything that rebuilds the contact table comes before a step, so that a record
//     reads the forces of the step before it;
//   a checkpoint between steps every `checkpoint_steps` of the stage and every
//     `checkpoint_minutes` of wall time, and at a stop request, which then ends the
//     run with Interrupted: resuming re-enters the loop at its top, exactly there.
// Over MPI ranks (LabTestOptions::ranks, docs/engine.md "Domain decomposition") the
// specimen is cut into slabs for the loop and each rank steps its part; the whole is
// put together on every rank for a record, a checkpoint, and the upkeep when it is
// due, and is what the World holds after the loop — the bits of one process.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/lab_test.hpp"
#include "sandwall/scenarios/sphere_order.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

// What the loop asks of a test's loading.
class LoadingStage {
 public:
  virtual ~LoadingStage() = default;

  virtual double measure() const = 0;        // the loading measure now (ε1 -, u_x m)
  virtual double final_measure() const = 0;  // where the stage ends (or its estimate, for the ETA)
  // Whether the stage has ended at `measure`: by default once it reaches its final
  // value; a stage that ends on what it records (a stress reached) says so after a
  // record.
  virtual bool finished(double measure) const { return measure >= final_measure(); }
  virtual double measure_per_step() const = 0;  // its rate, for the ETA
  virtual bool record_due(double measure) const = 0;
  // Writes the record at `measure` (series row, outputs) and schedules the next;
  // returns the progress numbers of the line. The stage's World may be one rank's
  // part of the specimen: its measures come from analysis/balance.hpp, and `whole`
  // gives the whole specimen where a record needs its spheres (a snapshot).
  virtual std::string record(double measure, const std::function<const World&()>& whole) = 0;
  // Before the step after `stage_steps` steps of the stage.
  virtual void before_step(std::uint64_t stage_steps) = 0;
  // Whether before_step would change the World then. Over ranks it is asked of each
  // rank's part (the answers or-ed), and the whole specimen is put together for
  // before_step only when it is; one process calls before_step at every step.
  virtual bool upkeep_due(const World& part, std::uint64_t stage_steps) const = 0;
  // The stage's own state for a checkpoint, `wall_s` its wall time so far.
  virtual nlohmann::json checkpoint_state(double wall_s) const = 0;
  // Where the stage is, for the message of a stop ("u_x = 3.420 mm").
  virtual std::string describe(double measure) const = 0;
};

// A loading whose only upkeep is the spheres' spatial order (sphere_order.hpp): the
// cube's tests, whose grains cannot leave.
class OrderedLoading : public LoadingStage {
 public:
  OrderedLoading(World& world, SphereOrder& order) : world_(world), order_(order) {}
  void before_step(std::uint64_t stage_steps) override { order_.keep(world_, stage_steps); }
  bool upkeep_due(const World&, std::uint64_t stage_steps) const override {
    return SphereOrder::check_due(stage_steps);
  }

 private:
  World& world_;
  SphereOrder& order_;
};

struct LoadingSchedule {
  std::uint64_t step0 = 0;  // the World step at which the stage began
  std::uint64_t checkpoint_steps = 200'000;
  double checkpoint_minutes = 10.0;
  double wall_before = 0.0;  // s of the stage's wall time in the processes before a resume
};

struct LoadingResult {
  double wall_s = 0.0;              // s, of the whole stage, the processes before a resume included
  std::uint64_t process_steps = 0;  // steps by this process
  double process_seconds = 0.0;     // s, of this process
};

LoadingResult run_loading(LabRun& run, World& world, LoadingStage& stage, CsvSeries& series,
                          const LoadingSchedule& schedule);

}  // namespace sandwall
