#include "framework/materials/material_map.hpp"

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
std::vector<std::pair<int, SubsetScheme<dim>>> split_by_material(const QuadratureScheme<dim>& scheme,
                                                                 const MaterialMap& materials) {
  std::vector<std::vector<Index>> cells(materials.materials.size());
  std::vector<QuadraturePoint<dim>> points;
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.cell_points(c, points);
    if (points.empty()) continue;
    const Index mesh_cell = points.front().hint.cell;
    if (mesh_cell < 0)
      throw InputError("materials per region need integration cells that lie in mesh cells; the scheme '" +
                       scheme.name() + "' has none (use Gauss integration on the mesh cells)");
    cells[static_cast<std::size_t>(materials.id_of_cell(mesh_cell))].push_back(c);
  }
  std::vector<std::pair<int, SubsetScheme<dim>>> parts;
  for (std::size_t m = 0; m < cells.size(); ++m)
    if (!cells[m].empty()) parts.emplace_back(static_cast<int>(m), SubsetScheme<dim>(scheme, std::move(cells[m])));
  return parts;
}

template std::vector<std::pair<int, SubsetScheme<2>>> split_by_material<2>(const QuadratureScheme<2>&,
                                                                           const MaterialMap&);
template std::vector<std::pair<int, SubsetScheme<3>>> split_by_material<3>(const QuadratureScheme<3>&,
                                                                           const MaterialMap&);

}  // namespace xefg
