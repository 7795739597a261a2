// Global assembly of integrands over quadrature schemes into a CSC matrix whose sparsity
// pattern is built once from the basis-function graph (which basis functions share an
// integration cell), expanded to component dofs (DofMap interleaving). Cell matrices are
// added in place through the graph, so there are no triplets, no sorting per assembly and no
// allocation per point. Threads: build_pattern colours each scheme's cells so that no two
// cells of one colour share a basis function (greedy, ≤ 64 colours; 4 for a structured Q4
// mesh); add() runs colour after colour, the cells of a colour split over the threads, all
// writing straight into K — no private copies, and the same result for any thread count.
#pragma once

#include <map>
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
  struct Coloring {
    std::vector<Index> offsets;  ///< CSR: cells of colour k are cells[offsets[k] .. offsets[k+1])
    std::vector<Index> cells;
  };
  void add_cells(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, const Index* cells,
                 Index n_cells, double* values, double* rhs) const;
  const Approximation<dim>& approximation_;
  const DofMap& dofs_;
  int n_threads_;
  std::map<const QuadratureScheme<dim>*, Coloring> colorings_;
  std::vector<Index> graph_offsets_;  ///< CSR of the basis graph: neighbours of basis I, sorted
  std::vector<Index> graph_cols_;
};

extern template class Assembler<2>;
extern template class Assembler<3>;

}  // namespace xefg
