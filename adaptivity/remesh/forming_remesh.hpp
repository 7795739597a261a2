// The re-discretisation of a forming body (R-adaptivity as LS-DYNA means it; the step loop is
// framework/run/forming_run): the current boundary of the deformed body (deformed_boundary) is
// meshed anew by the CGAL mesher at the target spacing, the new boundary nodes a tool's surface
// cuts into go back onto it, the method is rebuilt on the new mesh (the new reference is the
// current configuration) and the history and velocity are carried over
// (adaptivity/transfer/history_transfer). Unlike the static R strategy
// (adaptivity/refine/error_relocation: nodes moved at fixed connectivity) the topology changes.
#pragma once

#include <nlohmann/json.hpp>

#include "framework/run/forming_discretisation.hpp"

namespace xefg {

/// The next discretisation of the current deformed body at physics.spec.remap.spacing;
/// records snapped_nodes, max_snap and, for explicit dynamics, kinetic_energy_change.
/// A FormingRediscretisation for run_forming.
FormingDiscretisation rediscretise_deformed_body(const FormingDiscretisation& current, const FormingPhysics& physics,
                                                 nlohmann::json& record);

/// The mesher puts new boundary nodes on chords between the old ones: on a curved tool (a
/// fillet) they lie inside it by the chord's sagitta, far deeper than the equilibrium
/// penetration of the penalty. The nodes of each tool's boundaries that lie inside it at load
/// time t go back onto its surface; records snapped_nodes and max_snap (the deepest).
void snap_to_tools(Mesh<2>& mesh, const std::vector<FormingTool>& tools, double t, nlohmann::json& record);

}  // namespace xefg
