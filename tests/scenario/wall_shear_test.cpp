// Small but real runs of the direct wall shear test: a 24 × 12 × 5 d50 box (~1,300
// grains), densest specimen (μ_c = 0°), σn = 100 kPa, sheared at I = 2e-3 to
// u_x = 2.5 mm. Fast rather than quasi-static; the bounds below leave room for that
// and are stated with what was measured when they were set.
#include <fmt/core.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sandwall/core/error.hpp"
#include "sandwall/io/config.hpp"
#include "sandwall/scenarios/run_state.hpp"
#include "sandwall/scenarios/scenario.hpp"
#include "sandwall/walls/saw_tooth.hpp"
#include "test_support.hpp"

using namespace sandwall;
using sandwall::testing::read_all;
using sandwall::testing::temp_path;

namespace {

// The 0.1·d50 ramp of older versions: most tests here shear a fraction of a mm, which
// the default ramp (2·d50) would make three to five times as long; RoughAndFlatWalls
// runs the default.
constexpr const char* kShortRamp = "shear.ramp_displacement=5e-5";

Config small_box(const std::string& dir, const std::vector<std::string>& extra) {
  Config c = Config::from_file(std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_Rn1.toml");
  for (const char* s : {"box.length_d50=24", "box.height_d50=12", "box.width_d50=5", "shear.inertial_number=2e-3",
                        "shear.displacement=2.5e-3", "shear.residual_from=1.5e-3", "shear.record_displacement=2e-5",
                        "run.threads=2", kShortRamp})
    c.set(s);
  c.set("run.output=\"" + dir + "\"");
  for (const auto& e : extra) c.set(e);
  return c;
}

struct ShearRun {
  nlohmann::json summary;
  std::vector<std::map<std::string, double>> series;
};

ShearRun run_small(const std::string& name, const std::vector<std::string>& extra) {
  const std::string dir = temp_path(name);
  std::filesystem::remove_all(dir);
  Config c = small_box(dir, extra);
  run_scenario(c, false, false, false);
  ShearRun r;
  r.summary = nlohmann::json::parse(read_all(dir + "/summary.json"));
  std::ifstream in(dir + "/series.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) head.push_back(cell);
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::map<std::string, double> row;
    std::size_t k = 0;
    for (std::string cell; std::getline(cells, cell, ','); ++k) row[head.at(k)] = std::stod(cell);
    r.series.push_back(row);
  }
  return r;
}

}  // namespace

// One test for both runs: ctest starts every test in its own process, so the two
// simulations are shared by the checks below rather than repeated for each.
TEST(WallShear, RoughAndFlatWalls) {
  // The default ramp, 2·d50.
  const ShearRun rough = run_small("wall_shear_rough", {"wall.roughness=1.0", "shear.ramp_displacement=1e-3"});
  const ShearRun flat = run_small("wall_shear_flat", {"wall.roughness=0.01", "shear.ramp_displacement=1e-3"});

  // σn is held by the top-wall servo: on average within 3 % and, but for a record in a
  // hundred, within 10 %. A box 24 grains long sheds its load in bursts, and each burst
  // leaves the servo a few hundred steps behind; one record of a run can catch a drop.
  // Measured on the rough wall, seeds 1–3: mean 1–2 %; the worst record 7.9 / 8.9 / 3.7 %
  // with the 0.1·d50 ramp of older versions, 31.6 / 28.2 / 2.1 % with today's 2·d50 (one
  // record each, at u_x = 2.0 and 1.8 mm, past the ramp), the next worst under 7 %.
  for (const ShearRun* r : {&rough, &flat}) {
    EXPECT_LT(r->summary["sigma_n_mean_relative_error"].get<double>(), 0.03);
    std::size_t off = 0;
    for (const auto& row : r->series) off += std::abs(row.at("sigma_n_Pa") / 100e3 - 1.0) > 0.10;
    EXPECT_LE(off, r->series.size() / 100) << "records with σn beyond 10 %";
  }

  // A flat wall (R_n = 0.01) slides: φw is the wall friction angle μ_w = 18° (measured
  // residual 18.1°, peak 19.8° at the start) and the specimen neither dilates nor
  // contracts (measured 0.01 %).
  EXPECT_NEAR(flat.summary["phi_w_res_deg"].get<double>(), 18.0, 2.0);
  EXPECT_LT(flat.summary["phi_w_max_deg"].get<double>(), 22.0);
  EXPECT_NEAR(flat.summary["eps_v_dilation_final_pct"].get<double>(), 0.0, 0.5);

  // A rough wall (R_n = 1) shears the sand itself: a clearly higher peak (measured
  // 49.8–54.1°), mobilised at once (φw above 40° before u_x = 0.5 mm: measured 50.5–55.0°
  // over seeds 1–3 and both ramps; where the largest window lies this box's bursts decide,
  // 0.16–1.52 mm), softening to a residual at least 5° lower (measured 35.6–43.7°), and the
  // dense specimen dilates (measured +3 to +5 %).
  const nlohmann::json& s = rough.summary;
  EXPECT_GT(s["phi_w_max_deg"].get<double>(), 40.0);
  EXPECT_GT(s["phi_w_max_deg"].get<double>(), flat.summary["phi_w_max_deg"].get<double>() + 15.0);
  double early = -90.0;
  for (const auto& row : rough.series)
    if (row.at("u_x_m") < 0.5e-3) early = std::max(early, row.at("phi_w_deg"));
  EXPECT_GT(early, 40.0);
  EXPECT_GT(s["phi_w_max_deg"].get<double>() - s["phi_w_res_deg"].get<double>(), 5.0);
  EXPECT_GT(s["eps_v_dilation_final_pct"].get<double>(), 1.0);

  // The box starts from rest and speeds up linearly in time over the ramp R = 2·d50:
  // u_x = v·τ²/(2·T_R), T_R = 2·R/v, to its velocity v at u_x = R (to within a step's
  // travel), then u_x grows at v.
  const double v = s["shear_velocity_m_per_s"].get<double>(), ramp = 1e-3, ramp_time = 2.0 * ramp / v;
  const double t0 = rough.series.front().at("time_s");
  EXPECT_EQ(rough.series.front().at("u_x_m"), 0.0);
  for (const auto& row : rough.series) {
    const double tau = row.at("time_s") - t0, u = row.at("u_x_m");
    const double expected = tau < ramp_time ? v * tau * tau / (2.0 * ramp_time) : ramp + v * (tau - ramp_time);
    EXPECT_NEAR(u, expected, 1e-3 * expected + 1e-9) << "τ " << tau;
  }

  // Leaked grains are counted and gone: the sphere count falls by exactly the count.
  for (const ShearRun* r : {&rough, &flat}) {
    const auto& first = r->series.front();
    const auto& last = r->series.back();
    EXPECT_EQ(first.at("spheres") - last.at("spheres"), last.at("leaked"));
    EXPECT_EQ(r->summary["leaked"].get<double>(), last.at("leaked"));
    EXPECT_EQ(r->summary["spheres"].get<double>(), last.at("spheres"));
    for (std::size_t k = 1; k < r->series.size(); ++k)
      EXPECT_GE(r->series[k].at("leaked"), r->series[k - 1].at("leaked"));
  }
}

// Configuration rules of the shear box, each naming its key.
TEST(WallShear, ConfigurationRulesNameTheirKey) {
  const auto rejects = [](const std::vector<std::string>& extra, const std::string& key) {
    Config c = small_box(temp_path("wall_shear_check"), extra);
    try {
      run_scenario(c, true, false, false);
      ADD_FAILURE() << "accepted: " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  rejects({"box.width_d50=4"}, "box.width_d50");        // below 3 × (d_max + skin) for the periodic grid
  rejects({"wall.groove_type=2"}, "wall.groove_type");  // with wall.roughness in the file
  rejects({"shear.residual_from=3e-3"}, "shear.residual_from");
  rejects({"shear.velocity=0.1"}, "shear.inertial_number");
  rejects({"box.gap_dmax=-1"}, "box.gap_dmax");
  rejects({"specimen.compaction_steps=50"}, "specimen.compaction_steps");              // fewer than one settling check
  rejects({"box.dimensions=2", "specimen.placement=\"grid\""}, "specimen.placement");  // a layer is grown
  rejects({"box.dimensions=4"}, "box.dimensions");
  rejects({"box.top_segments=7"}, "box.top_segments");  // strips under 4 d50 in a box 24 d50 long
}

// Over the flat floors of groove type 3 an open gap drains the box while the top wall
// compacts (in the 40-d50 box, 3,442 of ~3,700 grains left); prepared closed, no grain
// leaves before shearing, and the side walls stand at the gap when shearing starts.
TEST(WallShear, BoxClosedForPreparationKeepsItsGrains) {
  const std::string dir = temp_path("wall_shear_closed");
  std::filesystem::remove_all(dir);
  Config c = Config::from_file(std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_groove_type.toml");
  for (const char* s :
       {"box.length_d50=24", "box.height_d50=12", "box.width_d50=5", "wall.groove_type=3", "shear.inertial_number=2e-3",
        "shear.displacement=0.1e-3", "shear.residual_from=0", "run.threads=2", "output.vtk_interval=0"})
    c.set(s);
  c.set("run.output=\"" + dir + "\"");
  run_scenario(c, false, false, false);
  const auto s = nlohmann::json::parse(read_all(dir + "/summary.json"));
  EXPECT_EQ(s["leaked_preparation"].get<int>(), 0);
  EXPECT_GT(s["spheres"].get<int>(), 1000);
  EXPECT_LT(s["e0"].get<double>(), 0.7);
}

// The specimen grown in place (the default) against the grid route: fewer steps to
// the same criteria, the grooves filled, and the stage costs in the summary.
TEST(WallShear, GrownSpecimenPreparesInFewerSteps) {
  const std::vector<std::string> brief = {"shear.displacement=1e-4", "shear.residual_from=0", "output.vtk_interval=0"};
  std::vector<std::string> grid = brief;
  grid.push_back("specimen.placement=\"grid\"");
  const ShearRun grown = run_small("wall_shear_grown", brief), gridded = run_small("wall_shear_grid", grid);
  const auto steps = [](const ShearRun& r) { return r.summary["preparation_steps"].get<double>(); };
  // The series starts where the preparation ended.
  EXPECT_EQ(steps(grown), grown.series.front().at("step"));
  EXPECT_EQ(steps(gridded), gridded.series.front().at("step"));
  // Measured when this was written: 62,600 grown against 142,200 from the grid (the
  // runs are deterministic; the bound says "less than half", which the design is for).
  EXPECT_LT(steps(grown), 0.5 * steps(gridded));
  EXPECT_GT(grown.summary["preparation_wall_s"].get<double>(), 0.0);
  EXPECT_GT(grown.summary["shear_wall_s"].get<double>(), 0.0);
  // Both dense: the densest these grains get in this small box (measured 0.592 grown,
  // 0.610 from the grid).
  EXPECT_LT(grown.summary["e0"].get<double>(), 0.65);
  EXPECT_LT(gridded.summary["e0"].get<double>(), 0.65);
  EXPECT_EQ(grown.summary["leaked_preparation"].get<int>(), 0) << "a box closed for preparation keeps its grains";

  // The lateral stress each route leaves (σxx/σyy as the shear begins). Grains grown
  // under a top wall that gives way push it up and end with the larger stress
  // horizontal; compacted from above (the grid) or grown between fixed walls, they do
  // not. Measured when this was written: grown 1.11, grid 0.92, grown with the top
  // wall fixed 0.92 (quick box: 1.18, 0.96, 0.93); with the spheres in near-cube
  // Morton cells (another order of the sums, so other bits) the grid gave 0.83 — the
  // ratio of one small specimen moves by 0.1 with the last bits of its sums. The
  // bounds: a gap of 0.1 between the routes (measured 0.19), and the grid's larger
  // stress not horizontal: σxx/σyy below 1 — and above 0.5, since grains compacted
  // frictionless (μ_c = 0) are near an isotropic state, far above a frictional sand's
  // K0 ≈ 1 − sin 35° = 0.43.
  std::vector<std::string> fixed = brief;
  fixed.insert(fixed.end(), {"specimen.growth_top_wall=\"fixed\"", "specimen.growth_void_ratio=0.62"});
  const ShearRun fixed_top = run_small("wall_shear_grown_fixed", fixed);
  const auto lateral = [](const ShearRun& r) { return r.summary["lateral_stress_ratio_start"].get<double>(); };
  EXPECT_LT(lateral(gridded), 1.0);
  EXPECT_GT(lateral(gridded), 0.5);
  EXPECT_GT(lateral(grown), lateral(gridded) + 0.1);
  EXPECT_LT(lateral(fixed_top), lateral(grown) - 0.1);
  EXPECT_GT(gridded.summary["out_of_plane_stress_ratio_start"].get<double>(), 0.0);
}

// specimen.compaction_steps ends the settling at μ_c after that many steps, settled or
// not; the settling at the test friction still has to meet the criterion. In this box
// the whole preparation takes 62,600 steps uncapped (GrownSpecimenPreparesInFewerSteps),
// so a cap of 2,000 must end the settling at μ_c, at exactly growth + 2,000 steps. (So
// short a cap leaves the grains far from rest: measured e0 = 0.67 against 0.59; it is
// short only to keep the test quick.)
TEST(WallShear, CompactionStepsEndTheSettlingAtMuC) {
  const ShearRun capped = run_small("wall_shear_capped", {"shear.displacement=1e-4", "shear.residual_from=0",
                                                          "output.vtk_interval=0", "specimen.compaction_steps=2000"});
  const std::string log = read_all(temp_path("wall_shear_capped") + "/log.txt");
  EXPECT_NE(log.find("compacted: μ_c = 0.000°"), std::string::npos) << log;
  EXPECT_NE(log.find(", 12000 steps,"), std::string::npos) << "growth 10,000 + 2,000 settling steps:\n" << log;
  EXPECT_NE(log.find("specimen.compaction_steps"), std::string::npos) << log;
  // The normal-load settling that follows met the criterion, so the test ran from it.
  EXPECT_GT(capped.summary["preparation_steps"].get<double>(), 12000.0);
  EXPECT_EQ(capped.summary["preparation_steps"].get<double>(), capped.series.front().at("step"));
}

// The 2D mode (box.dimensions = 2, Fig. 4A): one layer of grains in the same box.
// Every grain stays on the layer's mid-plane and turns about z only, through the
// preparation and the shear (read from the last snapshot's state, bit for bit); the
// void ratio is the layer's 2D one; a flat wall slides at the wall friction, and a
// rough one shears the sand itself.
TEST(WallShear, TwoDimensionalLayerStaysInItsPlane) {
  const std::vector<std::string> layer = {"box.dimensions=2", "box.width_d50=1", "output.vtk_interval=0"};
  std::vector<std::string> flat_layer = layer;
  flat_layer.push_back("wall.roughness=0.01");
  const ShearRun rough = run_small("wall_shear_2d", layer), flat = run_small("wall_shear_2d_flat", flat_layer);
  const RunState end = load_run_state(temp_path("wall_shear_2d"), "end");
  EXPECT_EQ(end.periodic[2], false);
  const ParticleStore& p = end.world.particles;
  ASSERT_GT(p.size(), 150u);
  const double mid_plane = 0.5 * 0.5e-3;  // D/2, D = 1 d50 = 0.5 mm
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.position[i].z, mid_plane) << "sphere " << i;
    ASSERT_EQ(p.velocity[i].z, 0.0) << "sphere " << i;
    ASSERT_EQ(p.angular_velocity[i].x, 0.0) << "sphere " << i;
    ASSERT_EQ(p.angular_velocity[i].y, 0.0) << "sphere " << i;
  }
  EXPECT_EQ(rough.summary["spheres"].get<double>(), static_cast<double>(p.size()));
  EXPECT_TRUE(rough.summary["out_of_plane_stress_ratio_start"].is_null()) << "σzz is the constraint's in 2D";
  // Dense layers of discs: measured e0 = 0.234 (rough) and 0.219 (flat), an area
  // fraction of 0.81–0.82, near random close packing of discs (≈ 0.83); the 3D e0
  // of these grains is ≈ 0.59 in this box.
  for (const ShearRun* r : {&rough, &flat}) {
    EXPECT_GT(r->summary["e0"].get<double>(), 0.15);
    EXPECT_LT(r->summary["e0"].get<double>(), 0.30);
  }
  // The flat wall: the layer slides at μ_w = 18° (measured residual 18.3°, peak 18.5°)
  // with σn held on the layer's area l·D (measured within 0.07 %; the 3D test's bounds).
  EXPECT_NEAR(flat.summary["phi_w_res_deg"].get<double>(), 18.0, 2.0);
  EXPECT_LT(flat.summary["sigma_n_mean_relative_error"].get<double>(), 0.03);
  EXPECT_LT(flat.summary["sigma_n_max_relative_error"].get<double>(), 0.10);
  // The rough wall: a peak of the sand's (measured 56.2° at 1.58 mm, 46.0° over the
  // last millimetre). In this box 24 grains long the layer sheds its load in bursts
  // that the servo does not follow (σn off by 5 % on average, and once nearly
  // unloaded): the oscillation of 2D runs that Fig. 4A shows, so σn is not bounded here.
  EXPECT_GT(rough.summary["phi_w_max_deg"].get<double>(), 40.0);
  EXPECT_GT(rough.summary["phi_w_max_deg"].get<double>() - rough.summary["phi_w_res_deg"].get<double>(), 5.0);
}

// The top wall as three strips along the length, each on its own servo: every strip
// holds σn over its own third of the length (each servo's own target, within the
// 10 % the servo's largest error is allowed in these fast runs), they stand at
// heights of their own, and the box's N and h are theirs summed and averaged.
TEST(WallShear, TopSegmentsEachHoldTheNormalStress) {
  const ShearRun r = run_small("wall_shear_top_segments", {"box.top_segments=3", "shear.displacement=0.5e-3",
                                                           "shear.residual_from=0.3e-3", "output.vtk_interval=0"});
  const RunState end = load_run_state(temp_path("wall_shear_top_segments"), "end");
  ASSERT_EQ(end.world.walls.size(), 6u);  // bottom, left, right and three strips
  const double d50 = 0.5e-3, strip_area = 8 * d50 * 5 * d50, sigma_n = 100e3;
  double n = 0.0, h = 0.0;
  std::vector<double> heights;
  for (std::size_t k = 3; k < 6; ++k) {
    const Wall& w = end.world.walls[k];
    EXPECT_NEAR(w.force.y / strip_area, sigma_n, 0.10 * sigma_n) << w.name;
    n += w.force.y;
    ASSERT_FALSE(w.is_plane()) << "a strip is a mesh, with edges";
    heights.push_back(std::get<MeshShape>(w.shape).mesh.vertices.front().y + w.translation.y);
    h += heights.back() / 3.0;
  }
  EXPECT_FALSE(heights[0] == heights[1] && heights[1] == heights[2]) << "each strip finds its own height";
  const auto& last = r.series.back();
  EXPECT_NEAR(last.at("N_N"), n, 1e-6 * n);  // the series' N is the strips' sum (its digits)
  EXPECT_NEAR(last.at("h_m"), h, 1e-9 * h);
  EXPECT_NEAR(end.upper.y, h, 1e-12);  // the run state's box reaches the mean height
  EXPECT_GT(r.summary["phi_w_max_deg"].get<double>(), 30.0);
}

// Constant normal stiffness (shear.normal_stiffness = k): the top wall holds
// σn = σn0 + k·Δh. From one prepared specimen, sheared at constant σn and at CNS.
TEST(WallShear, ConstantNormalStiffnessFollowsTheSpring) {
  const ShearRun specimen =
      run_small("wall_shear_cns_specimen", {"shear.displacement=0.05e-3", "shear.residual_from=0"});
  const std::string load = "specimen.load=\"" + temp_path("wall_shear_cns_specimen") + "/specimen.state\"";
  const std::vector<std::string> shear{load, "shear.displacement=1.0e-3", "shear.residual_from=0.5e-3"};
  std::vector<std::string> spring = shear;
  const double k = 1e9;  // Pa/m: the ~70 µm this dense specimen dilates in 1 mm raise σn by ~70 %
  spring.push_back("shear.normal_stiffness=1e9");
  const ShearRun constant = run_small("wall_shear_cns_constant", shear);
  const ShearRun cns = run_small("wall_shear_cns", spring);
  EXPECT_EQ(cns.summary["normal_stiffness_Pa_per_m"].get<double>(), k);
  const double h0 = cns.summary["h0_m"].get<double>();
  // Past the first 0.1 mm (the ramp and the first contacts' rise) σn is the spring's:
  // the servo lags a dilating specimen by v_h·ΣK·dt/g, as at constant σn.
  double worst = 0.0;
  for (const auto& row : cns.series) {
    if (row.at("u_x_m") < 0.1e-3) continue;
    const double target = 100e3 + k * (row.at("h_m") - h0);
    worst = std::max(worst, std::abs(row.at("sigma_n_Pa") / target - 1.0));
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(cns.summary["sigma_n_max_relative_error"].get<double>(), worst, 0.05);
  // The specimen dilates against the spring: σn rises, and with it the shear stress
  // (τ_max above the constant-σn run's); the friction mobilised is no higher.
  EXPECT_GT(cns.summary["sigma_n_end_kPa"].get<double>(), 120.0);
  EXPECT_GT(cns.summary["tau_max_kPa"].get<double>(), constant.summary["tau_max_kPa"].get<double>());
  EXPECT_LT(cns.summary["phi_w_max_deg"].get<double>(), constant.summary["phi_w_max_deg"].get<double>() + 1.0);
  // Less dilation than at constant σn: the spring resists it.
  EXPECT_LT(cns.summary["eps_v_dilation_final_pct"].get<double>(),
            constant.summary["eps_v_dilation_final_pct"].get<double>());
  (void)specimen;
}

namespace {

// The points of `profile`, one a line, in m, every digit kept.
std::string profile_file(const std::string& name, const std::vector<WallPoint>& points) {
  const std::string path = temp_path(name);
  std::ofstream out(path);
  out << "x_m,height_m\n";
  for (const WallPoint& q : points) out << fmt::format("{:.17g},{:.17g}\n", q.x, q.y);
  return path;
}

// The small box on the wall of the profile file at `path` instead of the example's
// saw-tooth (its `roughness` line left out).
Config small_box_on_profile(const std::string& dir, const std::string& path, const std::vector<std::string>& extra) {
  const std::string example = std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_Rn1.toml";
  std::string text = read_all(example);
  const auto line = text.find("roughness = 1.0");
  text.erase(line, text.find('\n', line) - line);
  Config c = Config::from_string(text, example);
  for (const char* s : {"box.length_d50=24", "box.height_d50=12", "box.width_d50=5", "shear.inertial_number=2e-3",
                        "shear.displacement=2.5e-3", "shear.residual_from=1.5e-3", "shear.record_displacement=2e-5",
                        "run.threads=2", kShortRamp})
    c.set(s);
  c.set("run.output=\"" + dir + "\"");
  c.set("wall.profile=\"" + path + "\"");
  for (const auto& e : extra) c.set(e);
  return c;
}

// The message of the InputError `check` gives for `c`, or "" when it accepts it.
std::string refusal(Config c) {
  try {
    run_scenario(c, true, false, false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// The saw-tooth of R_n = 1 given as one period of a measured profile is the built-in
// wall: the same mesh, volume and clearances, so the same run bit for bit.
TEST(WallShear, TheSawToothAsAProfileFileIsTheBuiltInWall) {
  const std::vector<std::string> short_run{"shear.displacement=0.3e-3", "shear.residual_from=0.1e-3"};
  const ShearRun built_in = run_small("wall_shear_teeth", short_run);
  const std::string path =
      profile_file("saw_tooth_Rn1.csv", SawToothProfile::from_roughness(1.0, 0.5e-3).profile().points());
  std::vector<std::string> periodic = short_run;
  periodic.push_back("wall.profile_periodic=true");
  const std::string dir = temp_path("wall_shear_teeth_file");
  std::filesystem::remove_all(dir);
  Config c = small_box_on_profile(dir, path, periodic);
  run_scenario(c, false, false, false);
  EXPECT_EQ(read_all(temp_path("wall_shear_teeth") + "/series.csv"), read_all(dir + "/series.csv"));
  const nlohmann::json summary = nlohmann::json::parse(read_all(dir + "/summary.json"));
  EXPECT_EQ(summary["e0"], built_in.summary["e0"]);
  EXPECT_EQ(summary["phi_w_max_deg"], built_in.summary["phi_w_max_deg"]);
  EXPECT_EQ(summary["roughness_Rn"].get<double>(), 1.0);
  EXPECT_EQ(summary["wall_roughness"], built_in.summary["wall_roughness"]);
  EXPECT_TRUE(summary["groove"].is_null());
  EXPECT_EQ(summary["wall_profile"]["file"].get<std::string>(), std::filesystem::path(path).filename().string());
  EXPECT_EQ(summary["wall_profile"]["digest"].get<std::string>().size(), 16u);
}

// What a profile may not be, each refused naming `wall.profile` (or the saw-tooth key
// it would replace) before anything runs.
TEST(WallShear, ProfilesThatCannotBeAWallAreRefused) {
  const std::string dir = temp_path("wall_shear_profile_check");
  const std::string teeth =
      profile_file("profile_teeth.csv", SawToothProfile::from_roughness(1.0, 0.5e-3).profile().points());
  // With the saw-tooth's own key beside it.
  EXPECT_NE(refusal(small_box_on_profile(dir, teeth, {"wall.roughness=0.5"})).find("drop wall.roughness"),
            std::string::npos);
  EXPECT_EQ(refusal(small_box_on_profile(dir, teeth, {"wall.profile_periodic=true"})), "");
  // Not periodic, one period cannot cover the box's path: 24 d50, 2.5 mm of travel and
  // 4 d_max at each end.
  const std::string too_short = refusal(small_box_on_profile(dir, teeth, {}));
  EXPECT_NE(too_short.find("wall.profile"), std::string::npos) << too_short;
  EXPECT_NE(too_short.find("must reach from"), std::string::npos) << too_short;
  // Points 10 µm apart (0.02·d50).
  const std::string fine = profile_file("profile_fine.csv", {{0.0, 0.0}, {10e-6, 1e-5}, {40e-3, 0.0}});
  EXPECT_NE(refusal(small_box_on_profile(dir, fine, {})).find("resample"), std::string::npos);
  // A file that is not the one the configuration's digest names (a changed profile).
  const std::string changed =
      refusal(small_box_on_profile(dir, teeth, {"wall.profile_periodic=true", "wall.profile_digest=\"0123\""}));
  EXPECT_NE(changed.find("is not the file this configuration was written with"), std::string::npos) << changed;
}

// Cyclic shear (shear.cycles): the box turns at ±A (two-way) or at +A and its start
// (one-way), within a step's travel; every record carries its path and cycles; each
// cycle is a row of cycles.csv and its end a snapshot where one is asked for. From one
// prepared specimen of the small box, 2 cycles of ±0.2 mm each way.
TEST(WallShear, CyclicShearTurnsAtItsAmplitudeAndReportsEachCycle) {
  run_small("wall_shear_cyclic_specimen", {"shear.displacement=0.05e-3", "shear.residual_from=0"});
  const std::string load = "specimen.load=\"" + temp_path("wall_shear_cyclic_specimen") + "/specimen.state\"";
  const double amplitude = 0.2e-3, record = 2e-5;
  const auto small_cyclic = [&](const std::string& dir, const std::string& form) {
    Config c = Config::from_file(std::string(SANDWALL_SOURCE_DIR) + "/examples/quick/wall_shear_cyclic.toml");
    for (const std::string& a :
         {std::string("box.length_d50=24"), std::string("box.height_d50=12"), std::string("box.width_d50=5"),
          std::string("shear.inertial_number=2e-3"), std::string("shear.record_displacement=2e-5"),
          std::string("run.threads=2"), std::string("output.vtk_interval=0"), load, std::string("shear.cycles=2"),
          std::string("shear.amplitude=0.2e-3"), "shear.cycle_form=\"" + form + "\"",
          std::string("output.snapshot_cycles=[1]"), "run.output=\"" + dir + "\""})
      c.set(a);
    return c;
  };
  // A cyclic shear has no final displacement or residual state of its own.
  for (const char* key : {"shear.displacement=1e-3", "shear.residual_from=1e-3"}) {
    Config c = small_cyclic(temp_path("wall_shear_cyclic_check"), "two_way");
    c.set(key);
    const std::string name = std::string(key).substr(0, std::string(key).find('='));
    EXPECT_NE(refusal(c).find(name), std::string::npos) << key;
  }
  for (const std::string form : {"two_way", "one_way"}) {
    const std::string dir = temp_path("wall_shear_cyclic_" + form);
    std::filesystem::remove_all(dir);
    Config c = small_cyclic(dir, form);
    run_scenario(c, false, false, false);
    const nlohmann::json summary = nlohmann::json::parse(read_all(dir + "/summary.json"));
    std::ifstream in(dir + "/series.csv");
    std::string header;
    std::getline(in, header);
    EXPECT_NE(header.find(",path_m,cycles"), std::string::npos) << header;
    std::vector<std::string> head;
    std::stringstream hs(header);
    for (std::string cell; std::getline(hs, cell, ',');) head.push_back(cell);
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
    };
    const double cycle_path = (form == "two_way" ? 4 : 2) * amplitude;
    double u_min = 1.0, u_max = -1.0, last_path = -1.0;
    for (std::string line; std::getline(in, line);) {
      std::vector<double> cells;
      std::stringstream ls(line);
      for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(std::stod(cell));
      const double u = cells[column("u_x_m")], path = cells[column("path_m")];
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      EXPECT_GE(path, last_path) << "the path only grows";
      EXPECT_NEAR(cells[column("cycles")], path / cycle_path, 1e-8);
      last_path = path;
    }
    // The turns: u_x within [−A, +A] (two-way) or [0, +A], up to a step's travel; a
    // record every 2e-5 m of path comes within that of each turn.
    const double step = summary["shear_velocity_m_per_s"].get<double>() * summary["time_step_s"].get<double>();
    const double lower = form == "two_way" ? -amplitude : 0.0;
    EXPECT_LE(u_max, amplitude + 2 * step);
    EXPECT_GE(u_max, amplitude - record);
    EXPECT_GE(u_min, lower - 2 * step);
    EXPECT_LE(u_min, lower + record);
    EXPECT_NEAR(last_path, 2 * cycle_path, 8 * step);  // each turn passed by a step at most
    // cycles.csv: a header and two cycles; τ positive forward, negative back.
    std::stringstream cycles(read_all(dir + "/cycles.csv"));
    std::vector<std::string> rows;
    for (std::string row; std::getline(cycles, row);) rows.push_back(row);
    ASSERT_EQ(rows.size(), 3u) << read_all(dir + "/cycles.csv");
    EXPECT_EQ(summary["cyclic"]["cycles_completed"].get<int>(), 2);
    EXPECT_GT(summary["cyclic"]["first_cycle"]["tau_amplitude_kPa"].get<double>(), 20.0);
    EXPECT_GT(summary["cyclic"]["first_cycle"]["shear_stiffness_MPa_per_m"].get<double>(), 0.0);
    EXPECT_TRUE(summary["phi_w_res_deg"].is_null());
    EXPECT_TRUE(std::filesystem::exists(dir + "/snapshots/cycle_1.state"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/snapshots/cycle_2.state"));
  }
}
