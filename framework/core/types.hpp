// Basic types shared by every module: the index type, fixed-size Eigen vectors and matrices
// templated on the spatial dimension, and the dynamic types used for global systems.
// Invariant: Index is the type of every basis, dof, node and cell index (signed, 32 bit,
// matching Eigen's sparse StorageIndex and SuiteSparse's int interfaces).
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cstdint>

namespace xefg {

using Index = int;

template <int dim>
using Vec = Eigen::Matrix<double, dim, 1>;
template <int dim>
using Mat = Eigen::Matrix<double, dim, dim>;

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, Index>;

/// Number of independent components of a symmetric strain/stress tensor in Voigt notation.
template <int dim>
inline constexpr int n_voigt = dim == 2 ? 3 : 6;

/// The 2D cross product a × b = a₀ b₁ − a₁ b₀ (the z component of the 3D one; twice the signed
/// area of the triangle (0, a, b)).
inline double cross(const Vec<2>& a, const Vec<2>& b) {
  return a[0] * b[1] - a[1] * b[0];
}

}  // namespace xefg
