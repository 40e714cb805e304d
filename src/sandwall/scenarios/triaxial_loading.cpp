#include "sandwall/scenarios/triaxial_loading.hpp"

#include <algorithm>
#include <cmath>

#include "sandwall/analysis/balance.hpp"
#include "sandwall/io/series_columns.hpp"
#include "sandwall/io/series_table.hpp"

namespace sandwall {
namespace {

// A lateral stress this far (relative) from σc is worth a warning in the log.
constexpr double kServoWarning = 0.05;

// The series names the sign of each strain: ε1 compression (shortening) positive, εv
// dilation positive, as in the wall shear test (docs/configuration.md "Signs").
struct CompressionRecord {
  std::uint64_t step;
  double time, eps_1, sigma_1, sigma_3, q, p, eps_v, e, coordination, unbalanced, inertial, sigma_x, sigma_z;
};

const SeriesColumns<CompressionRecord> kSeries{{
    {"step", "-", "{}", "World step", &CompressionRecord::step},
    {"time_s", "s", "{:.9e}", "World time", &CompressionRecord::time},
    {"eps_1_compression", "-", "{:.9e}", "ε1 = 1 − h/h0, shortening positive", &CompressionRecord::eps_1},
    {"sigma1_Pa", "Pa", "{:.9e}", "σ1, the mean of the two axial walls' stresses", &CompressionRecord::sigma_1},
    {"sigma3_Pa", "Pa", "{:.9e}", "σ3, the mean of the four lateral walls' stresses", &CompressionRecord::sigma_3},
    {"q_Pa", "Pa", "{:.9e}", "q = σ1 − σ3", &CompressionRecord::q},
    {"p_Pa", "Pa", "{:.9e}", "p = (σ1 + 2σ3)/3", &CompressionRecord::p},
    {"eps_v_dilation", "-", "{:.9e}", "εv = V/V0 − 1, dilation positive", &CompressionRecord::eps_v},
    {"void_ratio", "-", "{:.9e}", "e of the cell", &CompressionRecord::e},
    {"coordination_number", "-", "{:.6f}", "mean contacts per grain", &CompressionRecord::coordination},
    {"unbalanced_force_ratio", "-", "{:.6e}", "mean resultant over mean contact force", &CompressionRecord::unbalanced},
    {"inertial_number", "-", "{:.6e}", "I = ε̇·d50·√(ρ/p)", &CompressionRecord::inertial},
    {"sigma_x_Pa", "Pa", "{:.9e}", "the mean stress of the x walls", &CompressionRecord::sigma_x},
    {"sigma_z_Pa", "Pa", "{:.9e}", "the mean stress of the z walls", &CompressionRecord::sigma_z},
}};

}  // namespace

std::string triaxial_series_header() { return kSeries.header(); }
std::string triaxial_series_table() { return kSeries.markdown(); }

// The recorded curve, back in the analysis' convention (TriaxialPoint: both strains
// compression-positive).
std::vector<TriaxialPoint> read_triaxial_points(const std::string& path) {
  const SeriesTable series = SeriesTable::read(path);
  const std::vector<double> eps_1 = series.column("eps_1_compression"), s1 = series.column("sigma1_Pa"),
                            s3 = series.column("sigma3_Pa"), eps_v = series.column("eps_v_dilation");
  std::vector<TriaxialPoint> points;
  for (std::size_t i = 0; i < eps_1.size(); ++i) points.push_back({eps_1[i], s1[i], s3[i], -eps_v[i]});
  return points;
}

std::string TriaxialLoading::record(double strain, const std::function<const World&()>&) {
  const World& world = specimen_.world;
  const double s1 = 0.5 * (specimen_.wall_stress(CubeWall::y_minus) + specimen_.wall_stress(CubeWall::y_plus));
  const double sx = 0.5 * (specimen_.wall_stress(CubeWall::x_minus) + specimen_.wall_stress(CubeWall::x_plus));
  const double sz = 0.5 * (specimen_.wall_stress(CubeWall::z_minus) + specimen_.wall_stress(CubeWall::z_plus));
  const double s3 = 0.5 * (sx + sz);
  const double mean = (s1 + 2.0 * s3) / 3.0;
  const double dilation = specimen_.volume() / st_.v0 - 1.0;  // εv, dilation positive
  const double inertial = p_.strain_rate * p_.d50() * std::sqrt(p_.material.density / std::max(mean, 1e-30));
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
      kSeries.row({world.step_count(), world.time(), strain, s1, s3, s1 - s3, mean, dilation, specimen_.void_ratio(),
                   coordination_number(world), unbalanced_force_ratio(world), inertial, sx, sz}));
  st_.next_record += strain < p_.fine_until ? p_.fine_record_strain : p_.record_strain;
  return fmt::format("ε1={:.4f}  σ1={:.1f} kPa  σ3={:.1f} kPa  εv={:+.4f}", strain, s1 / 1e3, s3 / 1e3, dilation);
}

}  // namespace sandwall
