// Meshes from Gmsh (its C++ API; gmsh.h stays inside the Gmsh module, gmsh/gmsh_module.cpp,
// loaded by the first call: gmsh_module.hpp): a .geo or CAD file
// (.step, .stp, .brep, .iges) meshed at a given size, or a ready .msh read as it is. Physical
// groups name things: of dimension dim they become regions (cell lists), of dimension dim − 1
// boundary groups (the exterior facets they cover), of dimension 0 node sets. Invariants of the
// result: one cell type (T3, T6, Q4, Q9 in 2D; H8, T4, T10 in 3D), VTK node order, positive orientation,
// only nodes that cells use.
#pragma once

#include <filesystem>

#include "framework/mesh/mesh.hpp"

namespace xefg {

struct GmshOptions {
  std::filesystem::path file;
  double size = 0.0;                  ///< > 0: Mesh.MeshSizeMax for .geo/CAD files (ignored for .msh)
  bool verbose = false;               ///< Gmsh's own messages on the terminal
  std::size_t max_nodes = 5'000'000;  ///< refuse larger meshes (a size too small by mistake)
};

/// The mesh of the file in the wanted cell type: T3/T6 triangles (order 1/2), Q4/Q9 by
/// recombination (Frontal-Delaunay for quads), H8 as the file's own hexahedra (extruded or
/// transfinite volumes) or, failing that, by Gmsh's all-hex subdivision of tetrahedra; T4/T10 as
/// Gmsh's tetrahedra (order 1/2; on curved faces the T10 edge nodes lie on the surface). Throws
/// InputError naming the file for: a missing or unreadable file, Gmsh's meshing errors (its last
/// message), a mesh of another dimension or of element types that are not the wanted one; Error
/// when the Gmsh module cannot be loaded (its path and the loader's message).
template <int dim>
Mesh<dim> gmsh_mesh(const GmshOptions& options, CellType wanted);

extern template Mesh<2> gmsh_mesh<2>(const GmshOptions&, CellType);
extern template Mesh<3> gmsh_mesh<3>(const GmshOptions&, CellType);

}  // namespace xefg
