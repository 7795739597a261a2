// The rigid-body motions of an elasticity system as the near-null space an algebraic multigrid
// needs (LinearSolver::set_rigid_body_modes): 2D two translations and the in-plane rotation,
// 3D three translations and three rotations, evaluated at the nodes of the nodal basis functions
// (FE nodes; EFG's nodal parameters sit at the node positions, so the same modes). Invariants:
// the columns are orthonormal; rows of enriched dofs, multipliers and constrained dofs (a column
// of K with no off-diagonal value: symmetric elimination) are zero.
#pragma once

#include <vector>

#include "framework/approx/approximation.hpp"
#include "framework/field/dof_map.hpp"

namespace xefg {

/// The modes for the solved system K (K.rows() ≥ dofs.n_field_dofs(): multipliers follow the
/// field dofs), restricted to K's free dofs and orthonormalised (modified Gram–Schmidt; a mode
/// that the constraints remove entirely is dropped). With a displacement u (field dofs), about
/// the current configuration: the nodes moved by their nodal parameters, x_I = X_I + u_I (a
/// finite-strain tangent's near-null space is the rigid motions of the deformed body).
template <int dim>
Matrix rigid_body_modes(const Approximation<dim>& approximation, const DofMap& dofs, const SparseMatrix& K,
                        const Vector* displacement = nullptr);

/// The same for the dofs marked free (one flag per row of the system): a distributed run's
/// free dofs are those free in any rank's part.
template <int dim>
Matrix rigid_body_modes(const Approximation<dim>& approximation, const DofMap& dofs, const std::vector<char>& free,
                        const Vector* displacement = nullptr);

/// A dof is free when its column of K holds an off-diagonal nonzero (the pattern may keep
/// explicit zeros after elimination); otherwise it is constrained.
std::vector<char> free_dofs(const SparseMatrix& K);

extern template Matrix rigid_body_modes<2>(const Approximation<2>&, const DofMap&, const SparseMatrix&, const Vector*);
extern template Matrix rigid_body_modes<3>(const Approximation<3>&, const DofMap&, const SparseMatrix&, const Vector*);
extern template Matrix rigid_body_modes<2>(const Approximation<2>&, const DofMap&, const std::vector<char>&,
                                           const Vector*);
extern template Matrix rigid_body_modes<3>(const Approximation<3>&, const DofMap&, const std::vector<char>&,
                                           const Vector*);

}  // namespace xefg
