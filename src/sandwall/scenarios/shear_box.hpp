// ShearBox: the parallelly guided direct shear box of the wall friction test (paper
// §4, Fig. 3; docs/validation.md §3). Frame: x the shear direction, y up, z periodic.
//   bottom  the fixed rough wall (mesh) of a profile — the saw-tooth, or a measured one —,
//           valley floor at y = 0, peaks at y = h_g, long enough for the box to travel
//           the whole shear displacement;
//   left, right  rigid walls at x = 0 and x = l (meshes), stopping a gap above the
//           peaks, moving with the box;
//   top     a rigid plane holding σn by servo control, moving with the box — or
//           `top_segments` rigid strips (meshes) side by side along the length, each
//           on its own servo at σn (a load spread over the top as a uniform pressure);
// The specimen is prepared in the box itself: grains placed at random at a reduced
// size and grown in place (grain_growth.hpp) — or, the old route, on a grid above
// the gap — while the top wall servo-compacts them to σn with the compaction
// friction μ_c; the assembly settles. Grains that pass under a side wall and lie wholly outside the box have
// left it: they are removed and counted.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sandwall/control/stress_servo.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/compaction_search.hpp"
#include "sandwall/scenarios/grain_growth.hpp"
#include "sandwall/scenarios/packing_specimen.hpp"
#include "sandwall/scenarios/specimen.hpp"
#include "sandwall/walls/wall_profile.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

// Wall indices of the box, in the order they are added (scoped names, plain indices).
struct ShearBoxWall {
  // With top segments, `top` is the first (at the left wall) and the others follow it.
  static constexpr std::size_t bottom = 0, left = 1, right = 2, top = 3;
};

struct ShearBoxGeometry {
  double d50 = 0.5e-3;       // m, the size unit of the box and of its analysis
  double length = 0.1;       // m, l (x)
  double height = 0.02;      // m, h (y): the specimen height the grain count is drawn for
  double width = 0.005;      // m, D (z, periodic)
  double gap = 0.75e-3;      // m, side walls' lower edge above the groove peaks
  double travel = 7e-3;      // m, shear displacement the bottom wall must cover
  double travel_back = 0.0;  // m, how far the box goes back past its start (two-way cyclic shear)
  // The bottom wall's profile: a periodic one as its x stand (the saw-tooth's first
  // valley at the left wall's start), any other with its first point a margin of
  // 4·d_max before the box (bottom_wall_span).
  WallProfile bottom;
  // The rough wall: μ_w = 18°, rolling resistance, the facet stiffness rule.
  WallSurface bottom_surface{from_degrees(18.0), true, 2.0, false};
  // The side and top walls: smooth, rolling resistance, the facet stiffness rule.
  WallSurface box_surface{0.0, true, 2.0, false};
  double estimated_void_ratio = 0.55;  // -, for the number of grains that fill l × h × D
  // Whether the side walls stop the gap above the peaks already while the specimen
  // is prepared (the paper's geometry throughout), or reach down to the valley floor
  // until open_gap() — a box closed for preparation, as in the laboratory. Over the
  // flat floors of groove types 2–4 the gap is h_g + d_max high, and an open box
  // drains through it while the top wall compacts.
  bool gap_open_during_preparation = false;
  // The 2D mode (Fig. 4A): one layer of grains, centres on the plane z = D/2, moving
  // in the x–y plane only (WorldSettings::planar); z is not periodic, and D is the
  // layer's thickness for the stresses. A grain's solid is then its disc's prism,
  // π·r²·D, so that the void ratio is the layer's 2D one (docs/engine.md "2D mode").
  bool planar = false;
  // The top wall as this many rigid strips of equal length side by side along x, each
  // its own servo at σn (docs/engine.md "Shear box"): 1, the paper's rigid plate as
  // this project reads it; more, a top boundary that keeps the load spread along the
  // length, as a uniform pressure would, where the one plate rests on the sand
  // standing highest.
  std::size_t top_segments = 1;
};

// m, the x range the bottom wall covers: the box's length and travel (both ways), with
// margins of 4·d_max at both ends for grains pushed past the side walls.
struct BottomWallSpan {
  double x0 = 0.0, x1 = 0.0;
};
BottomWallSpan bottom_wall_span(const ShearBoxGeometry& geometry, double d_max);
// The bottom wall's line over its span (an InputError for a profile that does not
// cover it, naming `source`): a non-periodic profile starts at the span's start.
ProfileLine bottom_wall_line(const ShearBoxGeometry& geometry, double d_max, const std::string& source);

class ShearBox : public Specimen {
 public:
  // Draws grains (seeded) until their volume fills the box at the estimated void
  // ratio, unless `grains.count` is set, places them on a grid (spacing ≥ 1.05·d_max)
  // above the gap and closes the box; an InputError if the box is too small for them.
  // With PlacementMethod::growth the grains start at random places at a reduced size
  // in the volume they are estimated to fill and grow there in compact();
  // with PlacementMethod::grid they start on the old grid above the gap.
  static ShearBox place(const ShearBoxGeometry& geometry, const GrainSettings& grains, const Material& material,
                        const WorldSettings& settings, const PlacementSettings& placement, std::uint64_t seed);
  // The grains of a packing in the box: the geometry's length and width are the
  // packing's box (set by the caller), its grains above the groove profile — as
  // they are, or raised to clear it (`packing.lift`) — and the top wall on the
  // top of its box. An InputError names the line of a grain that reaches through the
  // profile, a side wall or another grain by more than the allowed overlap (through a
  // side wall or the top: dropped and counted instead with `packing.drop_outside`).
  static ShearBox from_packing(const ShearBoxGeometry& geometry, const PackingSpecimen& packing,
                               const Material& material, const WorldSettings& settings);

  ShearBoxGeometry geometry;
  ProfileLine bottom_line;             // the bottom wall's profile over its whole length
  std::size_t leaked = 0;              // grains removed since the last reset_leaked()
  std::size_t dropped = 0;             // grains of a packing left out (PackingSpecimen::drop_outside)
  bool growth_top_wall_fixed = false;  // PlacementSettings::growth_top_wall_fixed

  double shear_displacement() const;  // m, u_x of the box
  // m, y of the top wall (the mean of its segments': the height that holds the same
  // volume under one plane).
  double top() const;
  bool is_top(std::size_t wall) const {
    return wall >= ShearBoxWall::top && wall < ShearBoxWall::top + geometry.top_segments;
  }
  double left_edge() const;                                         // m, x of the left wall
  double area() const { return geometry.length * geometry.width; }  // m², top wall
  // m³, bounded by the actual wall surfaces: side walls, top wall and the bottom
  // wall's profile between the side walls (docs/engine.md "Specimen preparation").
  double enclosed_volume() const;
  double void_ratio() const override { return enclosed_volume() / solid_volume - 1.0; }
  std::size_t leaked_grains() const override { return leaked; }
  // From the left wall where it now stands, the valley floor and the periodic width
  // (the layer's thickness in the 2D mode, which has no images along z) up to the top.
  SpecimenFrame frame() const override;
  // m³, what a grain of radius r adds to solid_volume: its volume, or in the 2D mode
  // its disc's prism through the layer.
  double grain_solid(double r) const;
  // Specimen height above the valley floor (h for εv).
  double height() const { return top(); }
  double normal_force() const;  // N, N: vertical force of the sand on the top wall
  double shear_force() const;   // N, T: horizontal force of the sand against the box (top + sides)

  // Raises the side walls to the gap above the peaks (before shearing a specimen
  // prepared in a closed box).
  void open_gap();

  // Removes grains wholly outside the box (beyond a side wall's plane by more than
  // their radius); returns how many.
  std::size_t remove_leaked();
  // Whether a sphere at x of radius r is such a grain; whether `part` (this box's
  // World, or one rank's part of it) holds one.
  bool outside(double x, double r) const;
  bool any_outside(const World& part) const;

  // One servo per top segment, each holding `stress` over its own area.
  std::vector<StressServo> top_servos(double stress, double gain, double max_speed) const;
  // The largest relative error of a top segment's stress from `stress`.
  double top_stress_error(double stress) const;

  // The box's part of a preparation checkpoint: the leaked grains besides.
  nlohmann::json preparation_record() const override;
  void restore_preparation_record(const nlohmann::json& record) override;

 protected:
  // The top wall (each segment) on its servo; the side walls stay.
  void hold_stress(double stress, double gain, double max_speed) override;
  bool servo_while_growing() const override { return !growth_top_wall_fixed; }
  double stress_error(double stress) const override { return top_stress_error(stress); }
  std::string stress_error_name() const override { return "top stress error"; }
  // Grains that left the box are removed at every check (on the whole specimen, where
  // the preparation steps a part and one has left on any rank).
  void tidy() override {
    if (on_any_rank(any_outside(world))) on_whole(true, [this] { remove_leaked(); });
  }
  std::string progress_numbers() const override;
};

}  // namespace sandwall
