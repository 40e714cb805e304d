// The triaxial test's loading (loading_stage.hpp, stage "shear"): top and bottom
// walls approach at a constant axial strain rate while the four lateral walls hold σc,
// until the final axial strain; the compression's state a checkpoint carries, the
// columns of its series.csv and their reader.
#pragma once

#include <fmt/core.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sandwall/analysis/triaxial_response.hpp"
#include "sandwall/io/run_directory.hpp"
#include "sandwall/scenarios/loading_stage.hpp"
#include "sandwall/scenarios/triaxial_settings.hpp"

namespace sandwall {

// The shear stage's own state besides the World: what a checkpoint must hold for the
// stage to continue exactly where it stopped.
struct TriaxialState {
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
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(TriaxialState, h0, v0, e0, e0_inner, solid_volume, next_record,
                                                max_sigma3_error, inertial_sum, inertial_count, step0, time0,
                                                compaction, from_saved_specimen, order, preparation_wall_s,
                                                shear_wall_s)

// The header of series.csv (docs/configuration.md "Triaxial outputs").
std::string triaxial_series_header();
// Its columns as a markdown table (name, unit, meaning).
std::string triaxial_series_table();

// The recorded curve, back in the analysis' convention (TriaxialPoint: both strains
// compression-positive).
std::vector<TriaxialPoint> read_triaxial_points(const std::string& path);

// The compression: the loop's questions answered from the cell.
class TriaxialLoading : public OrderedLoading {
 public:
  TriaxialLoading(const TriaxialParams& p, CubeSpecimen& specimen, TriaxialState& st, CsvSeries& series,
                  const RunDirectory& dir)
      : OrderedLoading(specimen.world, st.order), p_(p), specimen_(specimen), st_(st), series_(series), dir_(dir) {}

  double measure() const override { return 1.0 - specimen_.size().y / st_.h0; }
  double final_measure() const override { return p_.final_strain; }
  double measure_per_step() const override { return p_.strain_rate; }
  bool record_due(double strain) const override { return strain >= st_.next_record; }
  std::string record(double strain, const std::function<const World&()>& whole) override;
  nlohmann::json checkpoint_state(double wall_s) const override {
    nlohmann::json driver = st_;
    driver["shear_wall_s"] = wall_s;
    return driver;
  }
  std::string describe(double strain) const override { return fmt::format("ε1 = {:.4f}", strain); }

 private:
  const TriaxialParams& p_;
  CubeSpecimen& specimen_;
  TriaxialState& st_;
  CsvSeries& series_;
  const RunDirectory& dir_;
};

}  // namespace sandwall
