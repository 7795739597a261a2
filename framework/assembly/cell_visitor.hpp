// Visits every integration cell of a scheme with its CellContext (shape data, current unknowns,
// committed history), one thread, in cell order: for post-processing nonlinear solutions
// (stresses, plastic strain, deformed volume) with exactly the data the residual saw.
#pragma once

#include <vector>

#include "framework/assembly/integrand.hpp"
#include "framework/assembly/quadrature_state.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

template <int dim, class F>
void for_each_cell_context(const QuadratureScheme<dim>& scheme, const Approximation<dim>& approximation,
                           const DofMap& dofs, const Vector& u, const QuadratureState* state, F&& f,
                           double time = 0.0) {
  PointValues<dim> pv;
  std::vector<double> u_cell;
  const int nc = dofs.n_components();
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.reinit(c, approximation, pv);
    const auto ids = pv.basis_ids();
    u_cell.resize(ids.size() * static_cast<std::size_t>(nc));
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (int k = 0; k < nc; ++k)
        u_cell[a * static_cast<std::size_t>(nc) + static_cast<std::size_t>(k)] = u[dofs.dof(ids[a], k)];
    std::span<const double> history;
    if (state) history = state->committed(c);
    const CellContext<dim> context{pv, c, nc, u_cell, history, {}, time};
    f(context);
  }
}

}  // namespace xefg
