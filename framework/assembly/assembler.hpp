// Global assembly of integrands over quadrature schemes into a CSC matrix whose sparsity
// pattern is built once from the basis-function graph (which basis functions share an
// integration cell), expanded to component dofs (DofMap interleaving). Cell matrices are
// added in place through the graph, so there are no triplets, no sorting per assembly and no
// allocation per point. Order and threads: build_pattern sorts each scheme's cells along a
// Z-order curve (of their supports' centroids) and cuts them into tiles of tile_cells (256)
// consecutive cells, so a tile's entries of K stay in cache while its cells add into them; tiles are
// coloured greedily so that no two tiles of one colour share a basis function (≤ 64 colours).
// add() runs colour after colour, the tiles of a colour split over the threads, all writing
// straight into K — no private copies, and the same sums in the same order for any thread
// count from 2 up (one thread, or fewer than 4000 cells, takes the plain Z-order instead: the
// same matrix to round-off). Scatter offsets: where each (a, b) pair of a cell's shapes sits in K is found once, in
// build_pattern, and kept per scheme and cell (16 bits each) when that takes at most the
// memory of K's values (Σ_cells n_c² ≤ 4 nnz(K); they take about 1/10 of it for FE and 1/3–1/2
// for MLS at dilation 2); add() uses them when the cell's ids are the ones seen then. Cells
// without kept offsets but with those ids (large supports: the EFG quadratic) are summed in
// dense blocks over the union of neighbouring cells' shapes, each block added into K once
// through the graph (BlockAccumulator; on the adaptive L-shape's EFG quadratic it halves the
// scatter's cost); any other cell finds its offsets on the fly, the plain reference path.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "framework/assembly/integrand.hpp"
#include "framework/assembly/quadrature_state.hpp"
#include "framework/core/thread_pool.hpp"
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
  /// Frees the basis graph, the schedules and the scatter offsets (for H8, about a tenth of K's
  /// memory), for a caller that has assembled its last matrix and needs the memory for the
  /// solve; adding into a matrix, or make_matrix(), needs build_pattern() again.
  void release_pattern();
  /// Adds the integrand over every cell of the scheme into K (must come from make_matrix)
  /// and/or f (size n_field_dofs); either may be null.
  void add(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K, Vector* f) const;
  /// Nonlinear terms (Integrand::uses_cell_context): as above at the field dofs u, with the
  /// scheme's integration-point history (required when the integrand keeps state; its trial
  /// part is written). K receives the tangent, f the residual.
  void add(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K, Vector* f,
           const Vector& u, QuadratureState* state, double time = 0.0) const;

  [[nodiscard]] Index n_graph_edges() const { return graph_offsets_.empty() ? 0 : graph_offsets_.back(); }
  /// Whether the scatter offsets of this scheme's cells are kept (see the header comment).
  [[nodiscard]] bool keeps_offsets(const QuadratureScheme<dim>& scheme) const {
    const auto found = offsets_.find(&scheme);
    return found != offsets_.end() && found->second.has_positions;
  }
  /// Keep (default) or never keep scatter offsets in later build_pattern calls (the memory
  /// bound above still applies); for memory-tight runs and for tests of both paths.
  void set_keep_offsets(bool keep) { keep_offsets_ = keep; }
  /// Sum the cells without kept offsets in dense blocks (default) or scatter each cell on its
  /// own through offsets found per cell (the plain reference path, for tests).
  void set_dense_blocks(bool dense) { dense_blocks_ = dense; }
  [[nodiscard]] const Approximation<dim>& approximation() const { return approximation_; }
  [[nodiscard]] const DofMap& dofs() const { return dofs_; }

 private:
  /// Cells tile after tile, tiles colour after colour: tile t is cells[tile_offsets[t] ..
  /// tile_offsets[t+1]), the tiles of colour k are color_offsets[k] .. color_offsets[k+1].
  struct Schedule {
    std::vector<Index> z_order;  ///< all cells in Z-order (the one-thread order)
    std::vector<Index> cells;
    std::vector<Index> tile_offsets;
    std::vector<Index> color_offsets;
  };
  /// Per cell c of a scheme: its basis ids (as in cell_support) ids[cell_start[c] ..
  /// cell_start[c+1]) and, for n = that count, the n × n offsets of shape a within graph row
  /// b at positions[position_start[c] + b · n + a].
  struct CellOffsets {
    std::vector<Index> cell_start;
    std::vector<Index> ids;
    std::vector<std::size_t> position_start;
    std::vector<std::uint16_t> positions;
    bool has_positions = false;  ///< positions kept (else only the supports)
  };
  struct NonlinearInput {
    const Vector* u = nullptr;
    QuadratureState* state = nullptr;
    double time = 0.0;
  };
  static constexpr std::size_t tile_cells = 256;
  void add_with(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, SparseMatrix* K, Vector* f,
                const NonlinearInput& nonlinear) const;
  /// From the cells' supports (CSR); empty when more than 64 colours would be needed.
  [[nodiscard]] Schedule make_schedule(const std::vector<Index>& offsets, const std::vector<Index>& ids) const;
  void add_cells(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand, const Index* cells,
                 Index n_cells, const CellOffsets* kept, double* values, double* rhs,
                 const NonlinearInput& nonlinear) const;
  /// Offsets of ids[a] within graph row ids[b] into out[b · n + a]; false when a pair is not
  /// in the pattern. slot: a map basis id → offset of n_basis entries (stale entries allowed).
  template <class Offset>
  bool find_offsets(std::span<const Index> ids, std::vector<Index>& slot, Offset* out) const;
  /// Adds the cell matrix ke (leading dimension ld) of the shapes ids into K's values, shape a
  /// of graph row ids[b] at offset positions[b · n + a].
  template <class Offset>
  void scatter_cell(std::span<const Index> ids, const double* ke, Index ld, const Offset* positions,
                    double* values) const;
  const Approximation<dim>& approximation_;
  const DofMap& dofs_;
  int n_threads_;
  mutable std::once_flag pool_once_;
  mutable std::unique_ptr<ThreadPool> pool_;  ///< the assembly threads, made by the first threaded add()
  std::map<const QuadratureScheme<dim>*, Schedule> schedules_;
  std::map<const QuadratureScheme<dim>*, CellOffsets> offsets_;
  bool keep_offsets_ = true;
  bool dense_blocks_ = true;
  /// Block size (dofs per side) of the dense accumulation: ~1.2 MB of doubles, inside L2.
  static constexpr int dense_block_dofs = 384;
  std::vector<Index> graph_offsets_;  ///< CSR of the basis graph: neighbours of basis I, sorted
  std::vector<Index> graph_cols_;
};

extern template class Assembler<2>;
extern template class Assembler<3>;

}  // namespace xefg
