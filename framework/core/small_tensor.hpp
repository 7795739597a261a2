// Determinant and inverse of a 3×3 matrix by cofactors, for any scalar (double or a dual
// number, framework/core/dual.hpp), so kinematics written with them differentiate exactly.
// The caller guarantees det ≠ 0 (a deformation gradient with J > 0).
#pragma once

#include <Eigen/Core>

namespace xefg {

template <class Scalar>
Scalar det3(const Eigen::Matrix<Scalar, 3, 3>& a) {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) - a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

/// The cofactor matrix cof(a) = det(a) a⁻ᵀ.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> cofactor3(const Eigen::Matrix<Scalar, 3, 3>& a) {
  Eigen::Matrix<Scalar, 3, 3> c;
  c(0, 0) = a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1);
  c(0, 1) = a(1, 2) * a(2, 0) - a(1, 0) * a(2, 2);
  c(0, 2) = a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0);
  c(1, 0) = a(0, 2) * a(2, 1) - a(0, 1) * a(2, 2);
  c(1, 1) = a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0);
  c(1, 2) = a(0, 1) * a(2, 0) - a(0, 0) * a(2, 1);
  c(2, 0) = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  c(2, 1) = a(0, 2) * a(1, 0) - a(0, 0) * a(1, 2);
  c(2, 2) = a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0);
  return c;
}

/// a⁻ᵀ (the transpose of the inverse), which the first Piola–Kirchhoff stress P = τ F⁻ᵀ needs.
template <class Scalar>
Eigen::Matrix<Scalar, 3, 3> inverse_transpose3(const Eigen::Matrix<Scalar, 3, 3>& a) {
  Eigen::Matrix<Scalar, 3, 3> c = cofactor3(a);
  const Scalar inv_det = Scalar(1.0) / det3(a);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) c(i, j) *= inv_det;
  return c;
}

}  // namespace xefg
