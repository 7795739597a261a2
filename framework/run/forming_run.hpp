// One quasi-static forming run shared by the forging apps (upsetting, ring compression, wheel
// forging): a finite-strain J2 body (any 2D method of the registry: FE cells or EFG nodes with
// their background) driven by prescribed motions of boundary groups (tied tool faces,
// symmetry) and pressed by rigid tools in penalty contact, stepped with cut-back. It writes
// force.csv (one row per converged step: stroke, the axial force of each motion and tool, the
// Newton iterations), a .pvd series of the deformed body (equivalent plastic strain, von Mises
// stress), and a summary (forces at the requested strokes, Newton residuals, timings per
// iteration). A run that stops early keeps all of these and reports status "failed" with the
// reason, and leaves checkpoint.bin (framework/run/forming_checkpoint.hpp) at its last
// converged step; checkpoints every n steps and a restart from one continue the run bit for bit.
// The run is a sequence of named stages over one FormingRun state (forming_run.cpp). The
// re-discretisation is passed in: it lives above the framework (adaptivity/remesh/forming_remesh).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/run/forming_discretisation.hpp"
#include "framework/run/forming_spec.hpp"

namespace xefg {

/// rediscretise: needed when spec.remap is active (Error otherwise).
nlohmann::json run_forming(const Mesh<2>& mesh, const FormingSpec& spec, const std::filesystem::path& out_dir,
                           const FormingRediscretisation& rediscretise = {});

}  // namespace xefg
