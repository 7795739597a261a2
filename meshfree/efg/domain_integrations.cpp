// The built-in domain integrations of EFG ([method] integration = ...), registered by name in
// registries.domain_integrations like any plugin's rule: Gauss on the node cells, a background
// grid, stabilised conforming and direct nodal integration, and QC3.
#include <cmath>

#include "meshfree/efg/background_grid.hpp"
#include "meshfree/efg/nodal_integration.hpp"
#include "meshfree/efg/quadratic_consistent_integration.hpp"
#include "meshfree/register_meshfree.hpp"

namespace xefg {

namespace {

/// The mean cell size √(area / cells) of a mesh (a background grid's default size).
double mean_cell_size(const Mesh<2>& mesh) {
  double area = 0.0;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto n = mesh.cell_nodes(c);
    const Vec<2> a = mesh.nodes[static_cast<std::size_t>(n[0])], b = mesh.nodes[static_cast<std::size_t>(n[1])],
                 d = mesh.nodes[static_cast<std::size_t>(n[2])];
    area += std::abs((b - a)[0] * (d - a)[1] - (b - a)[1] * (d - a)[0]);
  }
  return std::sqrt(area / static_cast<double>(mesh.n_cells()));
}

DomainSchemeMakers nodal_integration(bool smoothed) {
  return {[smoothed](const Mesh<2>& mesh) -> std::unique_ptr<QuadratureScheme<2>> {
            return std::make_unique<NodalIntegration>(mesh, smoothed);
          },
          nullptr};
}

}  // namespace

void register_domain_integrations(Registry<DomainIntegrationFactory>& r) {
  r.add("gauss", "Gauss on the node cells: gauss_points per direction (2D and 3D)", Schema(),
        [](const DomainIntegrationInput& in) -> DomainSchemeMakers {
          const int g = in.gauss_points;
          return {[g](const Mesh<2>& mesh) -> std::unique_ptr<QuadratureScheme<2>> {
                    return std::make_unique<MeshGauss<2>>(MeshGauss<2>::with_points_per_direction(mesh, g));
                  },
                  [g](const Mesh<3>& mesh) -> std::unique_ptr<QuadratureScheme<3>> {
                    return std::make_unique<MeshGauss<3>>(MeshGauss<3>::with_points_per_direction(mesh, g));
                  }};
        });
  r.add("background",
        "Gauss on a background grid of background_size (0: the mean cell size), outside cells culled, cut cells "
        "clipped, a triangle rule of degree 2 gauss_points - 1 on the pieces (2D)",
        Schema(), [](const DomainIntegrationInput& in) -> DomainSchemeMakers {
          const int g = in.gauss_points;
          const double size = in.background_size;
          return {[g, size](const Mesh<2>& mesh) -> std::unique_ptr<QuadratureScheme<2>> {
                    return std::make_unique<BackgroundGridIntegration>(mesh, size > 0.0 ? size : mean_cell_size(mesh),
                                                                       2 * g - 1);
                  },
                  nullptr};
        });
  r.add("scni", "stabilised conforming nodal integration (Chen et al. 2001; 2D)", Schema(),
        [](const DomainIntegrationInput&) { return nodal_integration(true); });
  r.add("nodal", "direct nodal integration (unstable; kept to show the failure; 2D)", Schema(),
        [](const DomainIntegrationInput&) { return nodal_integration(false); });
  r.add("qc3",
        "quadratically consistent 3-point integration on the node triangles (Duan et al. 2012: smoothed gradients, "
        "the quadratic patch test to round-off; T3 meshes, 2D)",
        Schema(), [](const DomainIntegrationInput&) -> DomainSchemeMakers {
          return {[](const Mesh<2>& mesh) -> std::unique_ptr<QuadratureScheme<2>> {
                    return std::make_unique<QuadraticConsistentIntegration>(mesh);
                  },
                  nullptr};
        });
}

}  // namespace xefg
