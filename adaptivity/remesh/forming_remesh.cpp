#include "adaptivity/remesh/forming_remesh.hpp"

#include <algorithm>

#include "adaptivity/remesh/deformed_boundary.hpp"
#include "adaptivity/transfer/history_transfer.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {

void snap_to_tools(Mesh<2>& mesh, const std::vector<FormingTool>& tools, double t, nlohmann::json& record) {
  double snapped = 0.0;
  int n_snapped = 0;
  for (const FormingTool& tool : tools) {
    std::vector<char> done(static_cast<std::size_t>(mesh.n_nodes()), 0);
    for (const std::string& b : tool.boundaries) {
      if (!mesh.boundaries.contains(b)) continue;
      for (const BoundaryFacet& f : mesh.boundaries.at(b))
        for (const int local : face_nodes(mesh.cell_type, f.face)) {
          const auto node = static_cast<std::size_t>(mesh.cell_nodes(f.cell)[static_cast<std::size_t>(local)]);
          if (done[node]) continue;
          done[node] = 1;
          Vec<2> n;
          const double d = tool.tool->distance(mesh.nodes[node], t, n);
          if (d < 0.0) mesh.nodes[node] -= d * n, snapped = std::max(snapped, -d), ++n_snapped;
        }
    }
  }
  record["snapped_nodes"] = n_snapped;
  record["max_snap"] = snapped;
}

FormingDiscretisation rediscretise_deformed_body(const FormingDiscretisation& current, const FormingPhysics& physics,
                                                 nlohmann::json& record) {
  const FormingSpec& spec = physics.spec;
  const double t = current.solver->time();
  const HistorySamples samples = sample_history(current, physics.solid);
  PolygonMeshOptions mesh_options;
  mesh_options.max_edge_length = spec.remap.spacing;
  Mesh<2> mesh =
      mesh_polygon(deformed_domain(*current.mesh, current.node_positions(), 0.5 * spec.remap.spacing), mesh_options);
  snap_to_tools(mesh, spec.tools, t, record);
  FormingDiscretisation next = make_forming_discretisation(std::move(mesh), physics, t);
  transfer_history(samples, next);
  if (current.dynamics) {  // the velocity field by MLS at the new nodes (their coefficients)
    if (next.approximation->n_basis() != next.mesh->n_nodes())
      throw InputError("explicit re-discretisation needs one basis function per node (" + spec.method.name + ")");
    transfer_velocity(samples, current, next, record);
  }
  return next;
}

}  // namespace xefg
