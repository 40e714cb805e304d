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
#include <vector>

#include "sandwall/world/world.hpp"

namespace sandwall {

enum class PlacementMethod {
  growth,  // random placement at reduced size, growth in place (the default)
  grid,    // a jittered grid at spacing 1.05·d_max, compacted from there (the old route)
};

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
  // The radius factor after `step` of `steps` steps of growth.
  double factor_at(std::uint64_t step, std::uint64_t steps) const {
    return from + (1.0 - from) * static_cast<double>(step) / static_cast<double>(steps > 0 ? steps : 1);
  }
};

// Grows every sphere's radius linearly in steps from growth.from to its final
// radius over `steps` steps (radii set every few steps), stepping the world with its
// controllers; every `check_every` steps `check(done)` runs (leak removal, progress).
// Ends with the exact final radii and marks the growth done; returns the steps taken.
// `first` > 0 continues a growth stopped after that many steps (a multiple of
// `check_every`, the World as it was then): the same bits as one never stopped.
std::uint64_t grow_grains(World& world, GrainGrowth& growth, std::uint64_t steps, std::uint64_t check_every,
                          const std::function<void(std::uint64_t)>& check, std::uint64_t first = 0);

}  // namespace sandwall
