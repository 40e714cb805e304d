#include "sandwall/dynamics/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "sandwall/core/parallel.hpp"

namespace sandwall {
namespace {

// sgn(v) without a branch: the sign of a velocity component is a coin toss in a
// packing at rest, and a mispredicted branch per component would dominate the step.
inline double sign(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }

// Seed paper eq. (7) on one component: F_k loses α_d·|F_k| against the direction of the
// mid-step velocity estimate.
inline double damped(double f, double velocity, double half_dt_over_inertia, double alpha) {
  const double v_mid = velocity + half_dt_over_inertia * f;
  return f - alpha * sign(v_mid) * std::abs(f);
}

inline Vec3 damped(const Vec3& f, const Vec3& velocity, double half_dt_over_inertia, double alpha) {
  return {damped(f.x, velocity.x, half_dt_over_inertia, alpha), damped(f.y, velocity.y, half_dt_over_inertia, alpha),
          damped(f.z, velocity.z, half_dt_over_inertia, alpha)};
}

}  // namespace

IntegrationResult integrate_spheres(ParticleStore& s, double dt, double local_damping,
                                    const std::vector<Vec3>& reference) {
  const std::size_t n = s.size();
  double max_drift2 = 0.0;
  std::size_t first_invalid = static_cast<std::size_t>(-1);
  std::size_t first_too_fast = static_cast<std::size_t>(-1);
#pragma omp parallel for schedule(static) reduction(max           \
                                                    : max_drift2) \
    reduction(min                                                 \
              : first_invalid, first_too_fast) if (n >= kParallelMinItems)
  for (std::size_t i = 0; i < n; ++i) {
    const double inv_m = s.inverse_mass[i];
    const double inv_i = s.inverse_inertia[i];
    Vec3 f = s.force[i];
    Vec3 t = s.torque[i];
    if (local_damping > 0.0) {
      f = damped(f, s.velocity[i], 0.5 * dt * inv_m, local_damping);
      t = damped(t, s.angular_velocity[i], 0.5 * dt * inv_i, local_damping);
    }
    Vec3& v = s.velocity[i];
    Vec3& w = s.angular_velocity[i];
    v += (dt * inv_m) * f;
    w += (dt * inv_i) * t;
    const Vec3 dx = dt * v;
    const Vec3 dtheta = dt * w;
    s.position[i] += dx;
    s.displacement[i] += dx;
    s.rotation[i] += dtheta;
    s.orientation[i] = rotated(s.orientation[i], dtheta);
    const double drift2 = norm2(s.position[i] - reference[i]);
    if (!(drift2 <= 1e300) || !is_finite(w)) first_invalid = std::min(first_invalid, i);
    if (norm2(dx) > 0.25 * s.radius[i] * s.radius[i]) first_too_fast = std::min(first_too_fast, i);
    max_drift2 = std::max(max_drift2, drift2);
  }
  return {max_drift2, first_invalid, first_too_fast};
}

}  // namespace sandwall
