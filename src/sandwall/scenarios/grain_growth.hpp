// Dense placement by growth in place (docs/engine.md "Specimen preparation"): the
// grains start at random places, without overlap, at a fraction f of their drawn
// size, in the volume the specimen is estimated to fill; they then grow to their
// size while the container's servo walls hold the compaction stress, so that they
// rearrange over distances of a fraction of a grain instead of travelling with a
// wall through several specimen heights. The friction during growth is the
// compaction friction μ_c: the specimen's density comes from it as before (a rough
// growth jams looser), and the servo walls move to wherever it jams.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/world/world.hpp"

namespace sandwall {

enum class PlacementMethod {
  growth,  // random placement at reduced size, growth in place (the default)
  grid,    // a jittered grid at spacing 1.05·d_max, compacted from there (the old route)
};

// d_max, the spacing of the grid route: a little room around the largest grain.
inline constexpr double kGridSpacingDmax = 1.05;

struct PlacementSettings {
  PlacementMethod method = PlacementMethod::growth;
  // -, solid fraction of the reduced grains in the estimated volume: random
  // placement fills it in a few tries per grain up to ≈ 0.35.
  double solid_fraction = 0.30;
  std::uint64_t growth_steps = 10'000;  // steps over which the grains reach their size
  // The shear box's top wall while the grains grow: held by the servo at the
  // compaction stress, or fixed at the height of `growth_void_ratio` (every wall
  // fixed, as in a growth between fixed walls), the servo taking over after.
  bool growth_top_wall_fixed = false;
  std::optional<double> growth_void_ratio;  // -, absent: the estimated void ratio
  // -, of the smaller radius: the grains wait (grow_grains' `pause`) while an overlap
  // is larger. Absent: they grow on schedule whatever their container does.
  std::optional<double> growth_max_overlap;
};

// f: the size at which grains of total volume V_s placed in V_s·(1 + e_est) fill
// the solid fraction φ_p, (φ_p·(1 + e_est))^(1/3), at most 1; for a layer of grains
// (dimensions = 2) areas instead of volumes, (φ_p·(1 + e_est))^(1/2).
double placement_radius_factor(const PlacementSettings& placement, double estimated_void_ratio, int dimensions = 3);

// Grains placed at a fraction of their size and the radii they grow to.
struct GrainGrowth {
  std::vector<double> final_radius;  // m, by sphere id (ParticleStore::id)
  double from = 1.0;                 // radius factor at placement
  bool done = true;
  std::uint64_t progress = 0;  // steps of growth done: the World's steps since it began, less the pauses'
  std::uint64_t paused = 0;    // World steps the growth has waited so far (grow_grains' `pause`)
  bool waiting = false;        // until the next check
  // The radius factor after `step` of `steps` steps of growth.
  double factor_at(std::uint64_t step, std::uint64_t steps) const {
    return from + (1.0 - from) * static_cast<double>(step) / static_cast<double>(steps > 0 ? steps : 1);
  }
};

// The `pause` of grow_grains for a PlacementSettings::growth_max_overlap (none where
// it is absent): the growth outruns servo walls at their speed limit — in the quick box
// the top wall bore 42 σc at μ_c = 0° and 63 σc at μ_c = 30°, the largest overlaps
// 0.26 and 0.44 of a radius, and at μ_c = 89° the guard's 0.5 stopped the run
// (docs/engine.md "Specimen preparation"). Waiting while an overlap exceeds the
// limit, the grains grow no faster than the walls make room.
std::function<bool()> growth_pause(const World& world, std::optional<double> max_overlap);

// The progress line of a growth: its radius factor, `extra` (the container's), its
// steps and those it waited.
std::string growing_line(const GrainGrowth& growth, std::uint64_t steps, const std::string& extra);

// Grows every sphere's radius linearly in steps from growth.from to its final
// radius over `steps` steps of growth (radii set every few steps), stepping the world
// with its controllers; every `check_every` World steps `pause()` decides whether the
// next `check_every` steps keep the radii (the grains grow no faster than their
// container's walls make room for them), then `check(growth.progress)` runs (leak
// removal, checkpoints, progress). Ends with the exact final radii and marks the
// growth done; returns the World steps taken. A growth never paused takes `steps`
// steps. A GrainGrowth with progress (its counts and `waiting` as a checkpoint
// written at a check holds them, the World as it was then) continues a growth
// stopped there: the same bits as one never stopped. More than `max_steps` steps of
// waiting is a NumericalError: the walls never made room.
std::uint64_t grow_grains(World& world, GrainGrowth& growth, std::uint64_t steps, std::uint64_t check_every,
                          const std::function<void(std::uint64_t)>& check, const std::function<bool()>& pause,
                          std::uint64_t max_steps);

}  // namespace sandwall
