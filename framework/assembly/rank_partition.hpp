// One rank's share of a distributed static solve (mpirun -n P, P > 1): the geometry, nodes,
// approximation and dof map are replicated (every rank builds them, identically), the work is
// partitioned. Cells by recursive coordinate bisection of their centroids weighted by their
// points (coordinate_bisection.hpp: deterministic, no communication, the same for any scheme:
// FE cells, EFG background cells), each to exactly one rank; the boundary rules' facets by the
// same cuts (rank_scheme.hpp); each basis function (its dofs) to the rank whose region holds
// its node, so a rank owns the rows of the nodes near its cells, one contiguous range each
// (dof_ownership.hpp). EFG's supports reach nodes owned elsewhere: the node set is replicated,
// not ghosted (memory O(nodes) per rank), and those rows travel through PETSc's stash.
#pragma once

#include <memory>
#include <vector>

#include "framework/approx/approximation.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/quadrature/rank_scheme.hpp"
#include "framework/solvers/dof_ownership.hpp"

namespace xefg {

template <int dim>
struct RankPartition {
  std::shared_ptr<const CoordinateBisection<dim>> parts;
  std::unique_ptr<RankScheme<dim>> domain;  ///< this rank's cells of the domain scheme
  DofOwnership ownership;
};

/// The partition of `domain` and of the dofs into n_ranks parts, seen from `rank`. InputError
/// for an approximation with enriched functions (their dofs sit at no node).
template <int dim>
RankPartition<dim> partition_for_rank(const Approximation<dim>& approximation, const QuadratureScheme<dim>& domain,
                                      const DofMap& dofs, int n_ranks, int rank);

extern template RankPartition<2> partition_for_rank<2>(const Approximation<2>&, const QuadratureScheme<2>&,
                                                       const DofMap&, int, int);
extern template RankPartition<3> partition_for_rank<3>(const Approximation<3>&, const QuadratureScheme<3>&,
                                                       const DofMap&, int, int);

}  // namespace xefg
