// The volume of a sphere inside an axis-aligned box — the solid volume of an
// averaging cell, V_s = Σ volume(sphere ∩ cell), for its void ratio (docs/physics.md
// "Micro-to-macro"). Computed as ∫ A(z) dz over the sphere's slices, where A is the
// area of a disk inside a rectangle in closed form (quadrant areas by inclusion–
// exclusion); the integral is split where a slice's circle meets a rectangle side
// or corner, and each piece is integrated by 20-point Gauss–Legendre after a sine
// substitution that smooths the square-root behaviour at its ends:
// exact to round-off for a sphere wholly inside, and to ~1e-12 relative in general
// (the tests hold it to cap, half-, quarter- and eighth-sphere closed forms).
#pragma once

#include "sandwall/core/vec3.hpp"

namespace sandwall {

// Area of the disk of `radius` centred at the origin within [x0, x1] × [y0, y1].
double disk_rectangle_area(double radius, double x0, double x1, double y0, double y1);

// Volume of the sphere (centre, radius) within the box [lower, upper].
double sphere_box_volume(const Vec3& centre, double radius, const Vec3& lower, const Vec3& upper);

}  // namespace sandwall
