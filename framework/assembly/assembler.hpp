// Global assembly of integrands over quadrature schemes into a CSC matrix whose sparsity
// pattern is built once from the basis-function graph (which basis functions share an
// integration cell), expanded to component dofs (DofMap interleaving). Cell matrices are
// added in place through the graph, so there are no triplets, no sorting per assembly and no
// allocation per point; cells are split over up to n_threads threads, each with private
// value storage summed at the end (deterministic result for a given thread count).
#pragma once

#include <vector>

#include "framework/assembly/integrand.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

template <int dim>
class Assembler {
 public:
  Assembler(const Approximation<dim>& approximation, const DofMap& dofs, int n_threads = 2);

  /// Builds the basis graph from the cells of all schemes that will be assembled.
  void build_pattern(const std::vector<const QuadratureScheme<dim>*>& schemes);
  /// A field-dof square matrix with the pattern and zero values.
  [[nodiscard]] SparseMatrix make_matrix() const;
  /// Adds the integrand over every cell of the scheme into K (must come from make_matrix)
  /// and/or f (size n_field_dofs); either may be null.
  void add(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K, Vector* f) const;

  [[nodiscard]] Index n_graph_edges() const { return static_cast<Index>(graph_cols_.size()); }
  [[nodiscard]] const Approximation<dim>& approximation() const { return approximation_; }
  [[nodiscard]] const DofMap& dofs() const { return dofs_; }

 private:
  void add_range(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, Index begin, Index end,
                 double* values, double* rhs) const;
  const Approximation<dim>& approximation_;
  const DofMap& dofs_;
  int n_threads_;
  std::vector<Index> graph_offsets_;  ///< CSR of the basis graph: neighbours of basis I, sorted
  std::vector<Index> graph_cols_;
};

extern template class Assembler<2>;
extern template class Assembler<3>;

}  // namespace xefg
