// The global unknowns of a vector-valued problem and the index spaces that name them.
//
//   basis index     I ∈ [0, n_basis)            one per basis function of the Approximation
//                                               (FE node, EFG node, SPH particle; enriched
//                                               functions extend this range)
//   component dof   d = I · n_components + k    k ∈ [0, n_components): interleaved, so the
//                                               dofs of one basis function are contiguous
//   field dof       d ∈ [0, n_field_dofs)       all component dofs
//   multiplier dof  m ≥ n_field_dofs            Lagrange multipliers, appended to the linear
//                                               system by the lagrange BC method (LinearSystem;
//                                               not part of the DofMap or the Field)
//   constrained dof a field dof fixed by the direct method; it stays in the system as a
//                   trivial row (K_dd = s, f_d = s g, s = mean |diag K|) so the numbering never
//                   changes.
#pragma once

#include "framework/core/types.hpp"

namespace xefg {

class DofMap {
 public:
  DofMap(Index n_basis, int n_components) : n_basis_(n_basis), n_components_(n_components) {}

  [[nodiscard]] Index dof(Index basis, int component) const { return basis * n_components_ + component; }
  [[nodiscard]] Index n_basis() const { return n_basis_; }
  [[nodiscard]] int n_components() const { return n_components_; }
  [[nodiscard]] Index n_field_dofs() const { return n_basis_ * n_components_; }

 private:
  Index n_basis_;
  int n_components_;
};

}  // namespace xefg
