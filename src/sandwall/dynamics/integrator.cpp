#include "sandwall/dynamics/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "sandwall/core/lanes.hpp"

namespace sandwall {
namespace {

// sgn(v) without a branch: the sign of a velocity component is a coin toss in a
// packing at rest, and a mispredicted branch per component would dominate the step.
SANDWALL_LANE_INLINE double sign(double v) { return static_cast<double>((v > 0.0) - (v < 0.0)); }
SANDWALL_LANE_INLINE LaneReal sign(const LaneReal& v) {
  return select(v > 0.0, LaneReal(1.0), LaneReal(0.0)) - select(v < 0.0, LaneReal(1.0), LaneReal(0.0));
}
SANDWALL_LANE_INLINE double magnitude(double v) { return std::abs(v); }
SANDWALL_LANE_INLINE LaneReal magnitude(const LaneReal& v) { return stdx::abs(v); }

// The paper's eq. (7) on one component: F_k loses α_d·|F_k| against the direction of the
// mid-step velocity estimate.
template <class R>
SANDWALL_LANE_INLINE R damped(const R& f, const R& velocity, const R& half_dt_over_inertia, double alpha) {
  const R v_mid = velocity + half_dt_over_inertia * f;
  return f - alpha * sign(v_mid) * magnitude(f);
}

template <class R, class V>
SANDWALL_LANE_INLINE V damped(const V& f, const V& velocity, const R& half_dt_over_inertia, double alpha) {
  return {damped(f.x, velocity.x, half_dt_over_inertia, alpha), damped(f.y, velocity.y, half_dt_over_inertia, alpha),
          damped(f.z, velocity.z, half_dt_over_inertia, alpha)};
}

// One sphere's state through one step, generic over one sphere (double, Vec3) and
// kLanes spheres (LaneReal, Vec3Lanes): the same arithmetic either way.
template <class R, class V>
struct SphereStep {
  V force, torque, velocity, angular_velocity, position, displacement, rotation;
  BasicQuaternion<R, V> orientation;
  R inverse_mass, inverse_inertia;
};

template <class R, class V>
SANDWALL_LANE_INLINE void advance(SphereStep<R, V>& s, double dt, double local_damping, bool planar) {
  V f = s.force;
  V t = s.torque;
  if (planar) {
    // The constraint takes up what would move the sphere out of its plane; the
    // velocities are zeroed too, so that a sphere that started with them stays in it.
    f.z = R(0.0);
    t.x = R(0.0);
    t.y = R(0.0);
    s.velocity.z = R(0.0);
    s.angular_velocity.x = R(0.0);
    s.angular_velocity.y = R(0.0);
  }
  if (local_damping > 0.0) {
    f = damped(f, s.velocity, R(0.5 * dt * s.inverse_mass), local_damping);
    t = damped(t, s.angular_velocity, R(0.5 * dt * s.inverse_inertia), local_damping);
  }
  s.velocity += R(dt * s.inverse_mass) * f;
  s.angular_velocity += R(dt * s.inverse_inertia) * t;
  const V dx = R(dt) * s.velocity;
  const V dtheta = R(dt) * s.angular_velocity;
  s.position += dx;
  s.displacement += dx;
  s.rotation += dtheta;
  s.orientation = rotated(s.orientation, dtheta);
}

SANDWALL_LANE_INLINE Vec3Lanes load_rows(const std::vector<Vec3>& a, std::size_t i) { return load_rows(a.data() + i); }
SANDWALL_LANE_INLINE void store_rows(const Vec3Lanes& v, std::vector<Vec3>& a, std::size_t i) {
  store_rows(v, a.data() + i);
}

SANDWALL_LANE_INLINE void integrate_one(ParticleStore& s, std::size_t i, double dt, double local_damping, bool planar,
                                        const std::vector<Vec3>& reference, IntegrationResult& c) {
  SphereStep<double, Vec3> x{s.force[i],        s.torque[i],         s.velocity[i], s.angular_velocity[i],
                             s.position[i],     s.displacement[i],   s.rotation[i], s.orientation[i],
                             s.inverse_mass[i], s.inverse_inertia[i]};
  advance(x, dt, local_damping, planar);
  s.velocity[i] = x.velocity;
  s.angular_velocity[i] = x.angular_velocity;
  s.position[i] = x.position;
  s.displacement[i] = x.displacement;
  s.rotation[i] = x.rotation;
  s.orientation[i] = x.orientation;
  const double drift2 = norm2(x.position - reference[i]);
  if (!(drift2 <= 1e300) || !is_finite(x.angular_velocity)) c.first_invalid = std::min(c.first_invalid, i);
  const Vec3 moved = dt * x.velocity;
  if (norm2(moved) > 0.25 * s.radius[i] * s.radius[i]) c.first_too_fast = std::min(c.first_too_fast, i);
  c.max_drift2 = std::max(c.max_drift2, drift2);
}

SANDWALL_LANE_INLINE void integrate_lanes(ParticleStore& s, std::size_t i, double dt, double local_damping, bool planar,
                                          const std::vector<Vec3>& reference, IntegrationResult& c) {
  const Quaternion* q = s.orientation.data() + i;
  SphereStep<LaneReal, Vec3Lanes> x{
      load_rows(s.force, i),
      load_rows(s.torque, i),
      load_rows(s.velocity, i),
      load_rows(s.angular_velocity, i),
      load_rows(s.position, i),
      load_rows(s.displacement, i),
      load_rows(s.rotation, i),
      {LaneReal([&](auto k) { return q[k].w; }),
       {LaneReal([&](auto k) { return q[k].v.x; }), LaneReal([&](auto k) { return q[k].v.y; }),
        LaneReal([&](auto k) { return q[k].v.z; })}},
      load_lanes(s.inverse_mass.data(), i),
      load_lanes(s.inverse_inertia.data(), i)};
  advance(x, dt, local_damping, planar);
  store_rows(x.velocity, s.velocity, i);
  store_rows(x.angular_velocity, s.angular_velocity, i);
  store_rows(x.position, s.position, i);
  store_rows(x.displacement, s.displacement, i);
  store_rows(x.rotation, s.rotation, i);
  for (std::size_t k = 0; k < kLanes; ++k)
    s.orientation[i + k] = {x.orientation.w[k], {x.orientation.v.x[k], x.orientation.v.y[k], x.orientation.v.z[k]}};

  const LaneReal drift2 = norm2(x.position - load_rows(reference, i));
  const LaneMask invalid = !(drift2 <= 1e300) || !stdx::isfinite(x.angular_velocity.x) ||
                           !stdx::isfinite(x.angular_velocity.y) || !stdx::isfinite(x.angular_velocity.z);
  const LaneReal radius = load_lanes(s.radius.data(), i);
  const LaneMask too_fast = norm2(LaneReal(dt) * x.velocity) > 0.25 * radius * radius;
  if (stdx::any_of(invalid)) c.first_invalid = std::min(c.first_invalid, i + stdx::find_first_set(invalid));
  if (stdx::any_of(too_fast)) c.first_too_fast = std::min(c.first_too_fast, i + stdx::find_first_set(too_fast));
  c.max_drift2 = std::max(c.max_drift2, stdx::hmax(drift2));
}

}  // namespace

void integrate_spheres(ParticleStore& s, std::size_t begin, std::size_t end, double dt, double local_damping,
                       bool planar, const std::vector<Vec3>& reference, bool simd_lanes, IntegrationResult& checks) {
  // Whole lane blocks, then the remainder one by one: each sphere gets the same bits
  // either way, and the checks (max, min) do not depend on order.
  std::size_t i = begin;
  if (simd_lanes)
    for (; i + kLanes <= end; i += kLanes) integrate_lanes(s, i, dt, local_damping, planar, reference, checks);
  for (; i < end; ++i) integrate_one(s, i, dt, local_damping, planar, reference, checks);
}

void merge(IntegrationResult& into, const IntegrationResult& part) {
  into.max_drift2 = std::max(into.max_drift2, part.max_drift2);
  into.first_invalid = std::min(into.first_invalid, part.first_invalid);
  into.first_too_fast = std::min(into.first_too_fast, part.first_too_fast);
}

}  // namespace sandwall
