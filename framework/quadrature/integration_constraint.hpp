// The integration constraint of Galerkin meshfree methods (Chen, Wu, Yoon & You 2001, eq. 20):
// a domain quadrature passes the linear patch test only if, for every basis function,
//   Σ_q ∇φ_I(x_q) w_q  =  Σ_b φ_I(x_b) n_b w_b      (discrete divergence theorem),
// with the boundary rule used for tractions. The largest residual, relative to the largest
// boundary term, is a cheap, general detector of integration too coarse or inconsistent for
// the basis (direct nodal integration, 1×1 Gauss): round-off for SCNI, small for high-order
// Gauss, O(1) for DNI.
#pragma once

#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

struct IntegrationConstraintReport {
  double max_relative_residual = 0.0;
  Index worst_basis = -1;
};

template <int dim>
IntegrationConstraintReport integration_constraint(const Approximation<dim>& approximation,
                                                   const QuadratureScheme<dim>& domain,
                                                   const std::vector<const QuadratureScheme<dim>*>& boundary);

}  // namespace xefg
