#include "framework/quadrature/rank_scheme.hpp"

#include <utility>

namespace xefg {

template <int dim>
Vec<dim> cell_centroid(const QuadratureScheme<dim>& scheme, Index c, std::vector<QuadraturePoint<dim>>& scratch) {
  scheme.cell_points(c, scratch);
  Vec<dim> centre = Vec<dim>::Zero();
  for (const QuadraturePoint<dim>& p : scratch) centre += p.x;
  return scratch.empty() ? centre : Vec<dim>(centre / static_cast<double>(scratch.size()));
}

namespace {

/// The cells of `scheme` whose centroid lies in the region of `rank`.
template <int dim>
std::vector<Index> cells_of_rank(const QuadratureScheme<dim>& scheme, const CoordinateBisection<dim>& parts, int rank) {
  std::vector<Index> cells;
  std::vector<QuadraturePoint<dim>> points;
  for (Index c = 0; c < scheme.n_cells(); ++c)
    if (parts.part_of(cell_centroid(scheme, c, points)) == rank) cells.push_back(c);
  return cells;
}

}  // namespace

template <int dim>
RankScheme<dim>::RankScheme(const QuadratureScheme<dim>& base, std::shared_ptr<const CoordinateBisection<dim>> parts,
                            int rank)
    : SubsetScheme<dim>(base, cells_of_rank(base, *parts, rank)), parts_(std::move(parts)), rank_(rank) {}

template <int dim>
RankScheme<dim>::RankScheme(std::unique_ptr<QuadratureScheme<dim>> base,
                            std::shared_ptr<const CoordinateBisection<dim>> parts, int rank)
    : RankScheme(*base, std::move(parts), rank) {
  owned_ = std::move(base);  // the subset refers to *base, which stays where it is
}

template <int dim>
std::unique_ptr<QuadratureScheme<dim>> RankScheme<dim>::boundary_rule(const Mesh<dim>& mesh, const std::string& group,
                                                                      int degree) const {
  return std::make_unique<RankScheme<dim>>(this->base().boundary_rule(mesh, group, degree), parts_, rank_);
}

template Vec<2> cell_centroid<2>(const QuadratureScheme<2>&, Index, std::vector<QuadraturePoint<2>>&);
template Vec<3> cell_centroid<3>(const QuadratureScheme<3>&, Index, std::vector<QuadraturePoint<3>>&);
template class RankScheme<2>;
template class RankScheme<3>;

}  // namespace xefg
