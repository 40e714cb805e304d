#include "sandwall/core/symmetric_eigen.hpp"

#include <algorithm>
#include <cmath>

namespace sandwall {

SymmetricEigen symmetric_eigen(const Matrix3& input) {
  Matrix3 a = input;
  Matrix3 v{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-32 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        // The rotation angle θ with tan 2θ = 2a_pq/(a_qq − a_pp), its tangent the smaller root.
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // a ← a·J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // a ← Jᵀ·a
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {  // v ← v·J
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return a[i][i] < a[j][j]; });
  SymmetricEigen e;
  for (int k = 0; k < 3; ++k) {
    e.values[k] = a[order[k]][order[k]];
    for (int r = 0; r < 3; ++r) e.vectors[r][k] = v[r][order[k]];
  }
  // Right-handed: the third axis the cross product of the first two.
  const auto& x = e.vectors;
  const double det = x[0][0] * (x[1][1] * x[2][2] - x[2][1] * x[1][2]) -
                     x[0][1] * (x[1][0] * x[2][2] - x[2][0] * x[1][2]) +
                     x[0][2] * (x[1][0] * x[2][1] - x[2][0] * x[1][1]);
  if (det < 0.0)
    for (int r = 0; r < 3; ++r) e.vectors[r][2] = -e.vectors[r][2];
  return e;
}

}  // namespace sandwall
