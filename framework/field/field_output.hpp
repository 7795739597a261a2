// ParaView output of an elasticity field on the cells of a mesh: point data "displacement"
// (at the mesh nodes), cell data "strain" and "stress" (Voigt, at the cell centre) and, when
// an exact solution is given, "error_density" (∫_cell (ε−ε_ex)ᵀD(ε−ε_ex) / |cell|, from the
// error scheme, which must integrate the same mesh cell by cell).
#pragma once

#include <filesystem>

#include "framework/field/error_norms.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

template <int dim>
VtkGrid elasticity_grid(const Mesh<dim>& mesh, const Field<dim>& field, ElasticModel model, const MaterialMap& material,
                        const QuadratureScheme<dim>* error_scheme = nullptr, const ExactSolution<dim>* exact = nullptr);

template <int dim>
void write_elasticity_vtu(const std::filesystem::path& path, const Mesh<dim>& mesh, const Field<dim>& field,
                          ElasticModel model, const MaterialMap& material, const QuadratureScheme<dim>& error_scheme,
                          const ExactSolution<dim>& exact);

/// The cells and nodes of a mesh as a VtkGrid without data.
template <int dim>
VtkGrid mesh_grid(const Mesh<dim>& mesh);

}  // namespace xefg
