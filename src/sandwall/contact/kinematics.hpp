// ContactKinematics: the geometry and relative motion of one touching pair, computed
// once per contact per step and handed to every slot of the contact law
// (shared kinematics, small law slots). "A" is the first body (always a
// sphere), "B" the second (a sphere, or a wall standing in as a sphere of radius k·R,
// docs/physics.md "Sphere–wall contact"). Everything a slot needs about the radii is
// precomputed here so that the slots never see the wall/sphere distinction.
// Each type is generic over its number type R and vector type V: (double, Vec3) for
// one contact, (LaneReal, Vec3Lanes) for kLanes contacts side by side
// (core/lanes.hpp); the plain names are the one-contact versions.
#pragma once

#include "sandwall/core/lane_inline.hpp"
#include "sandwall/core/vec3.hpp"

namespace sandwall {

template <class R, class V>
struct BasicContactKinematics {
  V normal;                  // unit, from A towards B
  R overlap = 0.0;           // m, U = R_A + R_B − |d| > 0
  V contact_point;           // m, x_c = x_A + (R_A − U/2)·n
  V tangential_velocity;     // m/s, of B relative to A at x_c, perpendicular to n
  V relative_spin;           // rad/s, ω_B − ω_A
  R mean_normal_spin = 0.0;  // rad/s, ½(ω_A + ω_B)·n: spin of the tangent plane about n
  R effective_radius = 0.0;  // m, R* = R_A·R_B/(R_A + R_B)
  R radius_product = 0.0;    // m², R_A·R_B in K_r = β·K_s·R_A·R_B (eq. 5)
  R rolling_lever = 0.0;     // m, (R_A + R_B)/2 in eq. (6), or min(R_A, R_B)
};
using ContactKinematics = BasicContactKinematics<double, Vec3>;

// The per-contact memory all slots share. Each slot owns named fields:
// the tangential slot `shear_force`, the rolling slot `rolling_moment`, the twisting
// slot `twisting_moment`; `previous_normal` lets the law carry the vectors from the
// previous tangent plane into the current one. A fixed layout of 10 doubles keeps
// the contact table one flat array that the force loop streams through.
template <class R, class V>
struct BasicContactHistory {
  V shear_force;            // N, on B
  V rolling_moment;         // N·m, on B
  R twisting_moment = 0.0;  // N·m, on B, along n
  V previous_normal;        // unit; meaningless while the history is zero
};
using ContactHistory = BasicContactHistory<double, Vec3>;

// What a law returns for one contact: the force and the pure moment acting on B
// (A receives the opposite), and the stiffnesses used by the time-step estimate.
template <class R, class V>
struct BasicContactResponse {
  V force_on_b;                  // N
  V moment_on_b;                 // N·m, rolling + twisting moment (not the lever-arm torque)
  R normal_force = 0.0;          // N, |F_n|
  R normal_stiffness = 0.0;      // N/m, tangent stiffness dF_n/dU
  R tangential_stiffness = 0.0;  // N/m
};
using ContactResponse = BasicContactResponse<double, Vec3>;

}  // namespace sandwall
