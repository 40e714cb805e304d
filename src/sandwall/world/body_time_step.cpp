#include "sandwall/world/body_time_step.hpp"

#include <cmath>
#include <limits>

#include "sandwall/dynamics/rigid_rotation.hpp"
#include "sandwall/world/world.hpp"

namespace sandwall {

BodyStiffness::BodyStiffness(const World& world)
    : world_(world), normal_(world.clumps.size(), 0.0), rotation_(world.clumps.size(), Matrix3{}) {}

void BodyStiffness::add(std::uint32_t sphere, const Vec3& contact_point, const Vec3& normal, double kn, double kt,
                        double kr) {
  const Clumps& c = world_.clumps;
  if (c.body_of.empty() || c.body_of[sphere] == Clumps::kNoBody) return;
  const std::uint32_t b = c.body_of[sphere];
  // From the centroid: the member's arm, then from its centre to the contact (the
  // member's own image, whatever the periods between it and the body's).
  const Vec3 r = c.member_arm(sphere) + (contact_point - world_.particles.position[sphere]);
  const Vec3 rn = cross(r, normal);
  const double r2 = norm2(r);
  normal_[b] += kn;
  Matrix3& k = rotation_[b];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      k[i][j] += kn * rn[i] * rn[j] + kt * ((i == j ? r2 : 0.0) - r[i] * r[j] - rn[i] * rn[j]) + (i == j ? kr : 0.0);
}

double BodyStiffness::critical_step() const {
  const Clumps& c = world_.clumps;
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < c.size(); ++b) {
    if (!(normal_[b] > 0.0)) continue;
    step = std::min(step, std::sqrt(c.mass[b] / normal_[b]));
    // K_rot in the body's principal frame, e_iᵀ·K·e_j with e_i the body axes, each
    // scaled by 1/√I_i: its largest eigenvalue is the fastest turn's ω².
    std::array<Vec3, 3> axis;
    for (int i = 0; i < 3; ++i) {
      Vec3 e{};
      e[i] = 1.0;
      axis[i] = to_fixed(c.orientation[b], e);
    }
    const Matrix3& k = rotation_[b];
    Matrix3 a{};
    for (int i = 0; i < 3; ++i) {
      Vec3 ke{};
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) ke[p] += k[p][q] * axis[i][q];
      for (int j = 0; j < 3; ++j)
        a[j][i] = dot(axis[j], ke) /
                  std::sqrt(c.inertia[b][static_cast<std::size_t>(i)] * c.inertia[b][static_cast<std::size_t>(j)]);
    }
    const SymmetricEigen e = symmetric_eigen(a);
    const double fastest = std::max({e.values[0], e.values[1], e.values[2]});
    if (fastest > 0.0) step = std::min(step, 1.0 / std::sqrt(fastest));
  }
  return step;
}

}  // namespace sandwall
