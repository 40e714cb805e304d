// PeriodicCell: grains between two rigid plane walls across y — y− fixed, y+ the
// loading wall — and periodic in x and z: a layer of sand without side walls, so that
// its lateral stress is the grains' own (the stress tensor, paper eq. 8) and no wall
// layering thins its packing at the sides (docs/studies/oedometer.md "A cell with
// periodic sides"). Prepared as every container (specimen.hpp): placed at random at
// a reduced size in the cube it is estimated to fill, the grains grow in place with
// the compaction friction μ_c under the top wall's servo; the lateral period stays
// the cube's edge, so the preparation is one-dimensional, not isotropic: the lateral
// stress is what the growth leaves (σh/σv 1.1–1.2 at 50 kPa for the quick oedometer's
// grains), the vertical the servo's.
#pragma once

#include <cstddef>
#include <string>

#include "sandwall/analysis/stress_tensor.hpp"
#include "sandwall/control/stress_servo.hpp"
#include "sandwall/scenarios/common_config.hpp"
#include "sandwall/scenarios/grain_growth.hpp"
#include "sandwall/scenarios/specimen.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

// Wall indices of the cell, in the order they are added.
struct PeriodicCellWall {
  static constexpr std::size_t bottom = 0, top = 1;  // named "y-", "y+"
};

class PeriodicCell : public Specimen {
 public:
  // Places `grains.count` spheres, sizes drawn from the distribution with `seed`, at
  // random at a reduced size in the cube of edge L, L³ = V_s·(1 + `estimated_void_ratio`),
  // periodic in x and z with period L, between walls at y = 0 and y = L. An InputError
  // for PlacementMethod::grid (a lattice across a periodic face) or a period below the
  // neighbour search's minimum (3 × (2·R_max + skin): too few grains).
  static PeriodicCell place(const GrainSettings& grains, const Material& material, const WorldSettings& settings,
                            const PlacementSettings& placement, double estimated_void_ratio, std::uint64_t seed,
                            const WallSurface& walls);

  Vec3 size() const;  // m: the periods along x and z, the walls' distance along y
  double height() const { return size().y; }
  double area() const;  // m², of a wall: the period's square
  double void_ratio() const override { return size().x * size().y * size().z / solid_volume - 1.0; }
  // The cell between its walls, periodic in x and z; d50 its grains' by mass.
  SpecimenFrame frame() const override;
  // Stress on a wall (Pa, compression positive).
  double wall_stress(std::size_t wall) const;
  // The grains' mean stress over the cell (Pa, compression positive; stress_tensor.hpp).
  Tensor3 stress() const;

  // The servo holding `stress` on the top wall.
  StressServo servo(double stress, double gain, double max_speed) const;

 protected:
  void hold_stress(double stress, double gain, double max_speed) override;
  double stress_error(double stress) const override;
  std::string stress_error_name() const override { return "top wall stress error"; }
};

}  // namespace sandwall
