// Eigenvalues and eigenvectors of a symmetric 3 × 3 matrix by cyclic Jacobi rotations
// (Golub & Van Loan, Matrix Computations, §8.5): each rotation zeroes one off-diagonal
// entry; sweeps repeat until the off-diagonal part is below round-off of the diagonal.
// Quadratic convergence; for 3 × 3 a handful of sweeps. Used once per clump template
// (its principal axes), never in a step.
#pragma once

#include <array>

namespace sandwall {

using Matrix3 = std::array<std::array<double, 3>, 3>;

struct SymmetricEigen {
  std::array<double, 3> values;  // ascending
  Matrix3 vectors;               // column k is the unit eigenvector of values[k]; a right-handed frame
};

SymmetricEigen symmetric_eigen(const Matrix3& a);

}  // namespace sandwall
