// The cantilever experiment: the Timoshenko beam solved by a chosen method on a structured
// (optionally distorted) discretisation, with errors against the exact solution, the seed
// paper's tip-deflection ratio, timings per phase and peak memory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "apps/cantilever/cantilever_exact.hpp"
#include "framework/assembly/essential_bc.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg::apps {

struct CantileverOptions {
  CantileverGeometry geometry;
  IsotropicElastic material{3.0e7, 0.3};
  ElasticModel model = ElasticModel::PlaneStress;
  std::string method = "fem-q4";          ///< fem-t3, fem-t6, fem-q4, fem-q9 (used when method_info is empty)
  std::optional<MethodInfo> method_info;  ///< any registered method (EFG, plugins)
  int nx = 16, ny = 4;                    ///< cells along the length and the depth
  double perturbation = 0.0;              ///< interior node perturbation / spacing, [0, 0.5)
  unsigned seed = 1;
  int error_gauss_points = 5;  ///< rule for the error norms
  BcOptions bc;
  SolverOptions solver;  ///< the [solver] section (read_solver: a registered solver's factory)
};

struct CantileverResult {
  nlohmann::json summary;  ///< summary.json content (method, dofs, nnz, errors, timings, ...)
  double tip_deflection_ratio = 0.0;
  double energy_rel = 0.0, l2_rel = 0.0;
  double strain_energy = 0.0;
  Index n_dofs = 0;
};

/// Runs the cantilever; if out_dir is not empty, writes cantilever.vtu there.
CantileverResult run_cantilever(const CantileverOptions& options, const std::filesystem::path& out_dir = {});

}  // namespace xefg::apps
