// The wall shear test's loading (loading_stage.hpp, stage "shear"): the box (side and
// top walls) moves along +x at constant velocity while the top wall holds σn, grains
// that leave the box are removed; the shear's state a checkpoint carries, the columns
// of its series.csv and their readers.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sandwall/analysis/wall_shear_response.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/io/series_table.hpp"
#include "sandwall/scenarios/loading_stage.hpp"
#include "sandwall/scenarios/run_outputs.hpp"
#include "sandwall/scenarios/wall_shear_settings.hpp"

namespace sandwall {

// The shear stage's own state besides the World: what a checkpoint must hold for the
// stage to continue exactly where it stopped.
struct WallShearState {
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
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(WallShearState, h0, e0, next_record, max_sigma_n_error,
                                                sigma_n_error_sum, inertial_sum, record_count, step0, time0,
                                                leaked_preparation, leaked_shear, compaction, from_saved_specimen,
                                                order, preparation_wall_s, shear_wall_s, lateral_stress_ratio,
                                                out_of_plane_stress_ratio)

// The header of series.csv (docs/configuration.md "Wall shear outputs").
std::string wall_shear_series_header();
// Its columns as a markdown table (name, unit, meaning).
std::string wall_shear_series_table();

// The recorded φw(u_x) and εv: what the summary is derived from.
std::vector<WallShearPoint> read_wall_shear_points(const SeriesTable& series);
// The same series with φw taken on the bottom wall, atan(T_bottom/N_bottom): the
// interface's own friction. The box walls' T also carries the force the local damping
// takes from the grains moving with the box, and the inertia of the box's load as the
// shear starts (docs/engine.md "Shear box"); both vanish in a quasi-static test. Empty
// for a series written before the bottom wall's forces were recorded.
std::vector<WallShearPoint> read_bottom_wall_points(const SeriesTable& series);

// The shear: the loop's questions answered from the box.
class WallShearLoading : public LoadingStage {
 public:
  WallShearLoading(const WallShearParams& p, ShearBox& box, WallShearState& st, CsvSeries& series, RunOutputs& outputs,
                   const RunDirectory& dir)
      : p_(p), box_(box), st_(st), series_(series), outputs_(outputs), dir_(dir) {}

  double measure() const override { return box_.shear_displacement(); }
  double final_measure() const override { return p_.displacement; }
  double measure_per_step() const override { return p_.velocity; }
  bool record_due(double u) const override { return u >= st_.next_record; }
  std::string record(double u, const std::function<const World&()>& whole) override;
  // Removing grains and sorting rebuild the contact table and with it every force row.
  void before_step(std::uint64_t stage_steps) override;
  bool upkeep_due(const World& part, std::uint64_t stage_steps) const override;
  nlohmann::json checkpoint_state(double wall_s) const override;
  std::string describe(double u) const override;

 private:
  const WallShearParams& p_;
  ShearBox& box_;
  WallShearState& st_;
  CsvSeries& series_;
  RunOutputs& outputs_;
  const RunDirectory& dir_;
};

}  // namespace sandwall
