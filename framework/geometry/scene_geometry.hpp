// The [geometry] section of a scene and the mesh it describes, for any method: a structured
// box (2D/3D, faces xmin … zmax), a polygon of straight edges and arcs with named edges (CGAL
// triangles, graded towards named edges or points), or a Gmsh file (.geo/CAD meshed at the
// scene's size, or a .msh) whose physical groups name boundaries, regions and points.
// The cell type follows the method: its FE cells, or for meshfree methods triangles in 2D
// (nodes and background cells) and hexahedra in 3D (boxes keep quads in 2D, as LS-DYNA's EFG).
#pragma once

#include <functional>
#include <string>

#include "framework/io/parameters.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

/// Adds the selector section [geometry] type = "box" | "polygon" | "gmsh" (required).
void add_geometry_section(Schema& scene);

/// The mesh of the section for the method; relative file paths are taken from scene_dir.
/// Throws InputError naming the key for a dimension or cell-type mismatch and bad geometry.
template <int dim>
Mesh<dim> scene_mesh(const Parameters& geometry, const MethodInfo& method, const std::filesystem::path& scene_dir,
                     bool show_progress);

/// The polygon geometry's circular arcs as a projection for mesh refinement: a point of a
/// boundary whose edges are all arcs of one circle is moved radially onto it; any other boundary
/// (straight edges, a box or a Gmsh geometry) keeps the point.
std::function<Vec<2>(const std::string& boundary, const Vec<2>& x)> scene_boundary_projection(
    const Parameters& geometry);

extern template Mesh<2> scene_mesh<2>(const Parameters&, const MethodInfo&, const std::filesystem::path&, bool);
extern template Mesh<3> scene_mesh<3>(const Parameters&, const MethodInfo&, const std::filesystem::path&, bool);

}  // namespace xefg
