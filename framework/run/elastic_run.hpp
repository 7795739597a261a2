// The one static linear-elasticity run path that every app shares (DESIGN.md "One run path"):
// mesh → approximation (by method) → domain scheme (the method's) → problem → solve → field →
// errors (against an optional exact solution), reactions, probes → VTK and the summary keys
// with timings per phase. Apps only describe the problem and add the quantities that need code.
// Invariant: the summary's time axis for studies, timings.compute_s, counts setup, assembly and
// solve; error norms and output are timed apart (timings.post_s).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/assembly/static_elasticity.hpp"
#include "framework/field/error_norms.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

template <int dim>
struct ElasticRunSpec {
  MethodInfo method;
  ElasticityProblem<dim> problem;
  BcOptions bc;
  SolverOptions solver;
  std::optional<ExactSolution<dim>> exact;               ///< errors.{l2,energy}_{rel,abs} when given
  int error_degree = 9;                                  ///< Gauss degree on the mesh cells for errors and energy
  std::vector<std::pair<std::string, Vec<dim>>> probes;  ///< name → point (u and stress reported)
  std::filesystem::path vtu;                             ///< empty: no ParaView output
  double mesh_seconds = 0.0;                             ///< the caller's meshing time (in setup_s)
};

/// The method's own domain scheme on the mesh (MethodInfo::make_scheme_2d/3d); InputError when
/// it has none in this dimension.
template <int dim>
std::unique_ptr<QuadratureScheme<dim>> domain_scheme(const MethodInfo& method, const Mesh<dim>& mesh);

template <int dim>
class ElasticRun {
 public:
  /// Runs everything; throws what the solve throws (NumericalError, InputError).
  ElasticRun(const Mesh<dim>& mesh, ElasticRunSpec<dim> spec);

  [[nodiscard]] const Mesh<dim>& mesh() const { return mesh_; }
  [[nodiscard]] const ElasticRunSpec<dim>& spec() const { return spec_; }
  [[nodiscard]] const Approximation<dim>& approximation() const { return *approximation_; }
  [[nodiscard]] const QuadratureScheme<dim>& domain() const { return *domain_; }
  [[nodiscard]] const Field<dim>& field() const { return *field_; }
  [[nodiscard]] const ElasticitySolution& solution() const { return solution_; }
  /// Errors (zero unless an exact solution was given) and the strain energy ½∫εᵀDε.
  [[nodiscard]] const ErrorNorms& errors() const { return errors_; }
  /// The Voigt stress D ε(u) at x.
  [[nodiscard]] VoigtVector stress(const Vec<dim>& x) const;
  /// The common summary.json keys (method, dofs, errors, reactions, probes, timings, ...).
  [[nodiscard]] nlohmann::json summary() const;

 private:
  const Mesh<dim>& mesh_;
  ElasticRunSpec<dim> spec_;
  std::unique_ptr<Approximation<dim>> approximation_;
  std::unique_ptr<DofMap> dofs_;
  std::unique_ptr<QuadratureScheme<dim>> domain_;
  ElasticitySolution solution_;
  std::unique_ptr<Field<dim>> field_;
  ErrorNorms errors_;
  double setup_s_ = 0.0, post_s_ = 0.0, total_s_ = 0.0;
};

extern template class ElasticRun<2>;
extern template class ElasticRun<3>;

}  // namespace xefg
