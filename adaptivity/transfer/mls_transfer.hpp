// Point data moved from one point set to another by a moving least-squares fit (the EFG
// approximation of meshfree/efg/mls built on the source points): v(x) = Σ_I φ_I(x) v_I. This is
// LS-DYNA's idea for re-discretisation (nodal values and integration-point history variables
// carried to a new node set); the fit reproduces its basis exactly, so a linear (with
// basis_order 2, a quadratic) field is transferred without error: the transfer's patch test.
// Supports: each source point's radius is `dilation` × the distance to its m-th nearest source
// point (m = the basis size), found with a cell list in O(N).
#pragma once

#include <vector>

#include "framework/core/types.hpp"
#include "meshfree/efg/mls.hpp"

namespace xefg {

/// values: one row per source point (any number of columns); returns one row per target point.
/// NumericalError (from the MLS) if a target point is not covered well enough by the sources.
template <int dim>
Matrix mls_transfer(const std::vector<Vec<dim>>& source, const Matrix& values, const std::vector<Vec<dim>>& target,
                    const MlsOptions& options = {});

extern template Matrix mls_transfer<2>(const std::vector<Vec<2>>&, const Matrix&, const std::vector<Vec<2>>&,
                                       const MlsOptions&);
extern template Matrix mls_transfer<3>(const std::vector<Vec<3>>&, const Matrix&, const std::vector<Vec<3>>&,
                                       const MlsOptions&);

}  // namespace xefg
