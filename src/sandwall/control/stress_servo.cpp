#include "sandwall/control/stress_servo.hpp"

#include <algorithm>
#include <cmath>

namespace sandwall {

namespace {
// The wall's normal points into the sand; the sand pushes the wall along −n.
Vec3 inward_normal(const Wall& w, const std::optional<Vec3>& normal) {
  return normal ? *normal : std::get<PlaneShape>(w.shape).normal;
}
}  // namespace

double StressServo::measured_stress(const World& world) const {
  const Wall& w = world.walls[wall];
  return -dot(w.force, inward_normal(w, normal)) / area(world);
}

void StressServo::operator()(World& world) const {
  Wall& w = world.walls[wall];
  const Vec3 n = inward_normal(w, normal);
  const double dt = world.time_step();
  const double a = area(world);
  const double measured = -dot(w.force, n);
  const double target = target_stress * a;
  double outward;  // m, this step's move along −n
  if (w.contact_count == 0 || w.stiffness <= 0.0) {
    outward = -max_speed * dt;
  } else {
    outward = gain * (measured - target) / w.stiffness;
    outward = std::clamp(outward, -max_speed * dt, max_speed * dt);
  }
  w.velocity = (-outward / dt) * n;
}

}  // namespace sandwall
