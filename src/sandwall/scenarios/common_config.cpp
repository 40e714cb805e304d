#include "sandwall/scenarios/common_config.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <limits>
#include <numbers>

#include "sandwall/core/error.hpp"

namespace sandwall {

Material read_material(Config& c, WorldSettings& world) {
  Material m;
  // Table 1, each default written once (contact/material.hpp); μ in the degrees the
  // configuration gives (18°: converting back would print 18.000000000000004).
  const Material d;
  const WorldSettings world_defaults;
  const std::string model = c.choice("material.contact_model", "linear", {"linear", "hertz_mindlin"});
  m.normal_model = model == "linear" ? NormalModel::linear : NormalModel::hertz_mindlin;
  // From a light grain to mass scaling by 10⁴ (quasi-static runs sped up); beyond,
  // a specimen never settles and the run ends late, blaming max_steps.
  m.density = c.real("material.density", d.density, Bounds::closed(10.0, 1e8), "kg/m³");
  m.contact_modulus = c.real("material.contact_modulus", d.contact_modulus, Bounds::positive(), "Pa, E_c");
  m.stiffness_ratio = c.real("material.stiffness_ratio", d.stiffness_ratio, Bounds::closed(1e-6, 1.0), "ν_c = K_s/K_n");
  // In the Hertz–Mindlin law it is the grains' Poisson ratio: E/(1 − ν²) and
  // G = E/(2(1 + ν)) (docs/engine.md "Contact law") need ν < 0.5 to stay physical.
  if (m.normal_model == NormalModel::hertz_mindlin && m.stiffness_ratio >= 0.5)
    c.fail("material.stiffness_ratio",
           fmt::format("with contact_model = \"hertz_mindlin\" it is the Poisson ratio ν and must be below 0.5 "
                       "({:.4g} here)",
                       m.stiffness_ratio));
  m.friction_angle = from_degrees(c.real("material.friction_angle_deg", 18.0, Bounds::half_open(0.0, 90.0), "degrees"));
  m.rolling = c.boolean("material.rolling", d.rolling);
  m.rolling_stiffness = c.real("material.rolling_stiffness", d.rolling_stiffness, Bounds::non_negative(), "β");
  m.rolling_limit = c.real("material.rolling_limit", d.rolling_limit, Bounds::non_negative(), "η");
  m.twisting = c.boolean("material.twisting", d.twisting);
  m.twisting_stiffness = c.real("material.twisting_stiffness", d.twisting_stiffness, Bounds::non_negative(), "β_tw");
  // YADE's CohFrictMat twists elastically without limit unless etaTwist ≥ 0 is set
  // (docs/yade.md): η_tw = ∞ here.
  if (c.boolean("material.twisting_unlimited", false)) {
    if (c.has("material.twisting_limit"))
      c.fail("material.twisting_limit", "give a limit η_tw or material.twisting_unlimited = true, not both");
    m.twisting_limit = std::numeric_limits<double>::infinity();
  } else {
    m.twisting_limit = c.real("material.twisting_limit", d.twisting_limit, Bounds::non_negative(), "η_tw");
  }
  if (m.twisting && !m.rolling) c.fail("material.twisting", "twisting resistance needs material.rolling = true");
  world.local_damping =
      c.real("material.local_damping", world_defaults.local_damping, Bounds::half_open(0.0, 1.0), "α_d");
  const std::string lever = c.choice("material.rolling_limit_radius", "mean", {"mean", "min"});
  m.rolling_limit_radius = lever == "mean" ? RollingLimitRadius::mean : RollingLimitRadius::min;
  return m;
}

void configure_world(World& w, const WorldSettings& settings, const Material& material) {
  w.settings = settings;
  w.add_material(material);
}

GrainSettings read_grains(Config& c, double default_d_min, double default_d_max, std::int64_t default_count) {
  GrainSettings g;
  const std::string kind = c.choice("grains.distribution", "linear", {"linear", "table"});
  if (kind == "linear") {
    const double d_min = c.real("grains.d_min", default_d_min, Bounds::positive(), "m");
    const double d_max = c.real("grains.d_max", default_d_max, Bounds::positive(), "m");
    if (d_min > d_max) c.fail("grains.d_min", fmt::format("d_min must not exceed d_max ({:.4g} m)", d_max));
    g.distribution = GrainSizeDistribution::linear(d_min, d_max);
  } else {
    const auto d = c.reals("grains.diameters", {}, Bounds::positive(), "m");
    const auto p = c.reals("grains.passing", {}, Bounds::closed(0.0, 1.0), "mass fraction");
    try {
      g.distribution = GrainSizeDistribution::table(d, p);
    } catch (const InputError& e) {
      c.fail("grains.diameters", e.what());
    }
  }
  // A default of 0: the count is optional (the container decides how many fill it).
  if (default_count > 0 || c.has("grains.count"))
    g.count =
        static_cast<std::size_t>(c.integer("grains.count", std::max<std::int64_t>(default_count, 1), 1, 100'000'000));
  return g;
}

CompactionParams read_compaction(Config& c, double stress, double test_friction, const CompactionParams& defaults,
                                 bool compacts) {
  CompactionParams k = defaults;
  k.stress = stress;
  const auto read_settling = [&] {
    k.unbalanced_force =
        c.real("specimen.unbalanced_force", defaults.unbalanced_force, Bounds::positive(), "-, settled below");
    k.stress_tolerance =
        c.real("specimen.stress_tolerance", defaults.stress_tolerance, Bounds::positive(), "-, relative");
    k.wall_max_speed = c.real("specimen.wall_max_speed", defaults.wall_max_speed, Bounds::positive(), "m/s");
    k.servo_gain = c.real("specimen.servo_gain", defaults.servo_gain, Bounds{0.0, 1.0, true, false}, "-");
    k.max_steps = static_cast<std::uint64_t>(
        c.integer("specimen.max_steps", static_cast<std::int64_t>(defaults.max_steps), 1, 1'000'000'000));
  };
  if (!compacts) {
    read_settling();
    return k;
  }
  if (c.has("specimen.target_void_ratio")) {
    k.target_void_ratio = c.real("specimen.target_void_ratio", 0.55, Bounds::positive(), "-");
    if (c.has("specimen.compaction_friction_deg"))
      c.fail("specimen.compaction_friction_deg",
             "give either specimen.target_void_ratio (μ_c is then searched) or a fixed compaction friction, not both");
  } else {
    // Read only without a target: its default in the effective configuration beside
    // a target would refuse that configuration when it is read again (a resume).
    k.friction = from_degrees(c.real("specimen.compaction_friction_deg", test_friction * 180.0 / std::numbers::pi,
                                     Bounds::closed(0.0, 89.0), "degrees, used without a target void ratio"));
  }
  k.void_ratio_tolerance =
      c.real("specimen.void_ratio_tolerance", defaults.void_ratio_tolerance, Bounds::positive(), "-");
  read_settling();
  if (c.has("specimen.local_damping") || defaults.local_damping)
    k.local_damping = c.real("specimen.local_damping", defaults.local_damping.value_or(0.08),
                             Bounds::half_open(0.0, 1.0), "α_d while compacting at μ_c");
  k.max_iterations = static_cast<int>(c.integer("specimen.max_iterations", defaults.max_iterations, 2, 100));
  // Read only where given: absent, the effective configuration has no such key, as
  // before the key existed (earlier runs resume).
  if (c.has("specimen.compaction_steps"))
    k.compaction_steps = static_cast<std::uint64_t>(
        c.integer("specimen.compaction_steps", 100'000, 100, static_cast<std::int64_t>(k.max_steps)));
  return k;
}

PlacementSettings read_placement(Config& c, bool shear_box, const PlacementSettings& defaults) {
  PlacementSettings s = defaults;
  const std::string method = c.choice("specimen.placement", "growth", {"growth", "grid"});
  s.method = method == "growth" ? PlacementMethod::growth : PlacementMethod::grid;
  s.solid_fraction = c.real("specimen.placement_solid_fraction", s.solid_fraction, Bounds::closed(0.01, 0.35),
                            "-, of the grains at their reduced size when placed");
  s.growth_steps = static_cast<std::uint64_t>(
      c.integer("specimen.growth_steps", static_cast<std::int64_t>(s.growth_steps), 1, 100'000'000));
  // Read only where given: absent, the growth never waits (as before the key existed).
  if (c.has("specimen.growth_max_overlap"))
    s.growth_max_overlap = c.real("specimen.growth_max_overlap", 0.25, Bounds::closed(0.01, 0.5),
                                  "-, of the smaller radius: the grains wait while an overlap is larger");
  if (!shear_box) {
    for (const char* key : {"specimen.growth_top_wall", "specimen.growth_void_ratio"})
      if (c.has(key)) c.fail(key, "applies to the wall shear box only (the cube grows under its six servo walls)");
    return s;
  }
  s.growth_top_wall_fixed =
      c.choice("specimen.growth_top_wall", s.growth_top_wall_fixed ? "fixed" : "servo", {"servo", "fixed"}) == "fixed";
  if (c.has("specimen.growth_void_ratio"))
    s.growth_void_ratio = c.real("specimen.growth_void_ratio", 0.6, Bounds::positive(),
                                 "-, of the volume the grains grow in (shear box, top wall fixed)");
  return s;
}

WallSurface read_wall_surface(Config& c, const std::string& prefix, double friction_deg, bool rolling,
                              const std::string& what) {
  WallSurface w;
  w.friction_angle =
      from_degrees(c.real(prefix + "friction_deg", friction_deg, Bounds::half_open(0.0, 90.0), "degrees, " + what));
  w.rolling = c.boolean(prefix + "rolling", rolling);
  // The wall stands in for a sphere of radius k·R (docs/physics.md "Sphere–wall contact").
  const std::string stiffness = c.choice(prefix + "stiffness", "facet", {"facet", "box", "half_space"});
  w.infinite_radius = stiffness == "half_space";
  w.radius_ratio = stiffness == "box" ? 1.0 : 2.0;
  return w;
}

void read_time(Config& c, WorldSettings& s) {
  s.time_step = c.real("time.time_step", 0.0, Bounds::non_negative(), "s; 0 = automatic");
  s.time_step_safety = c.real("time.safety", 0.5, Bounds::closed(1e-3, 1.0), "fraction of the critical step");
  s.time_step_interval = static_cast<int>(c.integer("time.estimate_interval", 100, 1, 1'000'000));
  s.max_overlap_fraction = c.real("time.max_overlap_fraction", 0.5, Bounds{0.0, 1.0, true, false},
                                  "of the smaller radius: a larger overlap stops the run");
}

RunSettings read_run(Config& c, const std::string& default_output) {
  RunSettings r;
  r.output = c.text("run.output", default_output);
  if (r.output.empty()) c.fail("run.output", "must name a directory (empty here)");
  r.threads = static_cast<int>(c.integer("run.threads", 0, 0, 1024));
  r.seed = static_cast<std::uint64_t>(c.integer("run.seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
  r.progress_interval = c.real("run.progress_interval", 10.0, Bounds::positive(), "s of wall time");
  return r;
}

}  // namespace sandwall
