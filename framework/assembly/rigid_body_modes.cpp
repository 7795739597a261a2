#include "framework/assembly/rigid_body_modes.hpp"

#include <vector>

namespace xefg {

std::vector<char> free_dofs(const SparseMatrix& K) {
  std::vector<char> free(static_cast<std::size_t>(K.cols()), 0);
  for (Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it)
      if (it.row() != j && it.value() != 0.0) {
        free[static_cast<std::size_t>(j)] = 1;
        break;
      }
  return free;
}

namespace {

/// Orthonormal columns spanning those of m (modified Gram–Schmidt, twice for round-off); a
/// column whose norm falls below 1e-10 of its original is dependent and dropped.
Matrix orthonormal_columns(const Matrix& m) {
  Matrix q(m.rows(), m.cols());
  Index kept = 0;
  for (Index k = 0; k < m.cols(); ++k) {
    Vector v = m.col(k);
    const double original = v.norm();
    for (int pass = 0; pass < 2; ++pass)
      for (Index j = 0; j < kept; ++j) v -= q.col(j).dot(v) * q.col(j);
    const double norm = v.norm();
    if (original == 0.0 || norm <= 1e-10 * original) continue;
    q.col(kept++) = v / norm;
  }
  return q.leftCols(kept);
}

}  // namespace

template <int dim>
Matrix rigid_body_modes(const Approximation<dim>& approximation, const DofMap& dofs, const SparseMatrix& K,
                        const Vector* displacement) {
  return rigid_body_modes<dim>(approximation, dofs, free_dofs(K), displacement);
}

template <int dim>
Matrix rigid_body_modes(const Approximation<dim>& approximation, const DofMap& dofs, const std::vector<char>& free,
                        const Vector* displacement) {
  constexpr int n_modes = dim == 2 ? 3 : 6;
  const Index n_nodal = approximation.n_nodal_basis();
  const auto position = [&](Index i) {
    Vec<dim> x = approximation.basis_node(i);
    if (displacement)
      for (int k = 0; k < dim; ++k) x[k] += (*displacement)[dofs.dof(i, k)];
    return x;
  };
  // About the nodes' centroid: the rotations stay of the translations' size (conditioning).
  Vec<dim> centre = Vec<dim>::Zero();
  for (Index i = 0; i < n_nodal; ++i) centre += position(i);
  if (n_nodal > 0) centre /= static_cast<double>(n_nodal);
  Matrix modes = Matrix::Zero(static_cast<Index>(free.size()), n_modes);
  for (Index i = 0; i < n_nodal; ++i) {
    const Vec<dim> x = position(i) - centre;
    // Translations e_k, then rotations about the axes: 2D (−y, x); 3D (−y, x, 0), (0, −z, y), (z, 0, −x).
    Eigen::Matrix<double, dim, n_modes> at_node = Eigen::Matrix<double, dim, n_modes>::Zero();
    at_node.template leftCols<dim>().setIdentity();
    if constexpr (dim == 2) {
      at_node.col(2) << -x[1], x[0];
    } else {
      at_node.col(3) << -x[1], x[0], 0.0;
      at_node.col(4) << 0.0, -x[2], x[1];
      at_node.col(5) << x[2], 0.0, -x[0];
    }
    for (int k = 0; k < dim; ++k) {
      const Index d = dofs.dof(i, k);
      if (free[static_cast<std::size_t>(d)]) modes.row(d) = at_node.row(k);
    }
  }
  return orthonormal_columns(modes);
}

template Matrix rigid_body_modes<2>(const Approximation<2>&, const DofMap&, const SparseMatrix&, const Vector*);
template Matrix rigid_body_modes<3>(const Approximation<3>&, const DofMap&, const SparseMatrix&, const Vector*);
template Matrix rigid_body_modes<2>(const Approximation<2>&, const DofMap&, const std::vector<char>&, const Vector*);
template Matrix rigid_body_modes<3>(const Approximation<3>&, const DofMap&, const std::vector<char>&, const Vector*);

}  // namespace xefg
