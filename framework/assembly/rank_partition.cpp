#include "framework/assembly/rank_partition.hpp"

#include <algorithm>

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
RankPartition<dim> partition_for_rank(const Approximation<dim>& approximation, const QuadratureScheme<dim>& domain,
                                      const DofMap& dofs, int n_ranks, int rank) {
  if (approximation.n_basis() != approximation.n_nodal_basis())
    throw InputError("approximation '" + approximation.name() +
                     "' has enriched functions, which a distributed run does not partition: run it without mpirun");
  std::vector<Vec<dim>> centroids(static_cast<std::size_t>(domain.n_cells()));
  std::vector<double> weights(centroids.size());
  std::vector<QuadraturePoint<dim>> points;
  for (Index c = 0; c < domain.n_cells(); ++c) {
    centroids[static_cast<std::size_t>(c)] = cell_centroid(domain, c, points);
    weights[static_cast<std::size_t>(c)] = static_cast<double>(std::max<std::size_t>(1, points.size()));
  }
  RankPartition<dim> out;
  out.parts = std::make_shared<const CoordinateBisection<dim>>(centroids, weights, n_ranks);
  out.domain = std::make_unique<RankScheme<dim>>(domain, out.parts, rank);
  std::vector<int> rank_of_basis(static_cast<std::size_t>(approximation.n_basis()));
  for (Index i = 0; i < approximation.n_basis(); ++i)
    rank_of_basis[static_cast<std::size_t>(i)] = out.parts->part_of(approximation.basis_node(i));
  out.ownership = own_dofs(rank_of_basis, dofs.n_components(), n_ranks);
  return out;
}

template RankPartition<2> partition_for_rank<2>(const Approximation<2>&, const QuadratureScheme<2>&, const DofMap&, int,
                                                int);
template RankPartition<3> partition_for_rank<3>(const Approximation<3>&, const QuadratureScheme<3>&, const DofMap&, int,
                                                int);

}  // namespace xefg
