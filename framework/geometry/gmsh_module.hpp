// The Gmsh module: gmsh_mesh's implementation in a shared module of its own (libxefg_gmsh.so,
// next to libxefg.so), so that Gmsh and what it links (OpenCASCADE, FLTK, ...: about 30 % of
// the symbol relocations of a process that links them) are loaded only by a run that meshes
// with Gmsh; every other run starts without them (the CLI's start-up, 0.45 s, was mostly those
// relocations). Invariant: the module exports one C function, xefg_gmsh_module, whose table
// lives as long as the process.
#pragma once

#include "framework/geometry/gmsh_mesh.hpp"

namespace xefg {

struct GmshModule {
  Mesh<2> (*mesh_2d)(const GmshOptions&, CellType);
  Mesh<3> (*mesh_3d)(const GmshOptions&, CellType);
};

/// The module's table, loaded by the first call (thread-safe); an Error naming the module's
/// path and the loader's message when it cannot be loaded.
const GmshModule& gmsh_module();

}  // namespace xefg
