// The bimaterial circular inclusion of Sukumar et al. 2001 (CMAME 190:6183) and Moës et al. 2003
// (CMAME 192:3163): an inclusion of radius a (material 1) in a matrix (material 2), the exact
// radial field of a disk of radius b loaded by u_r(b) = b, plane strain,
//   u_r = [(1 − b²/a²) α + b²/a²] r (r ≤ a),   u_r = (r − b²/r) α + b²/r (r ≥ a),
//   α = (λ₁ + μ₁ + μ₂) b² / ((λ₂ + μ₂) a² + (λ₁ + μ₁)(b² − a²) + μ₂ b²),
// imposed on the boundary of the square ]−1, 1]² (inside the disk, b = 2), on a structured T3
// mesh that does not follow the interface. Enrichment "ridge" (Moës et al.), another registered
// family, or "none" (the interface integrated exactly in cut cells, materials per point, no
// enrichment).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "enrichment/enrichment_kind.hpp"
#include "framework/assembly/static_elasticity.hpp"

namespace xefg::apps {

struct InclusionOptions {
  int n = 21;                        ///< cells per side of the square
  std::string enrichment = "ridge";  ///< a registered enrichment family's name, or "none"
  /// The family `enrichment` names (registries.enrichments); null: the built-in ridge.
  std::shared_ptr<const EnrichmentKind> kind;
  double a = 0.4, b = 2.0;
  IsotropicElastic inclusion{1.0, 0.25}, matrix{10.0, 0.3};
  SolverOptions solver;
  int error_degree = 9;
};

/// The exact displacement and gradient (plane strain).
void inclusion_exact(const InclusionOptions& o, const Vec<2>& x, Vec<2>& u, Mat<2>& grad);

nlohmann::json run_inclusion(const InclusionOptions& o, const std::filesystem::path& vtk_dir = {});

}  // namespace xefg::apps
