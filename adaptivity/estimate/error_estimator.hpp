// The interface of an a-posteriori error estimator (as MFEM's ErrorEstimator): from a solved
// 2D elasticity cycle (mesh, field, approximation's method, problem with its material and
// loads) to the indicators η_K² and a global estimate. Each estimator says which methods it
// serves, so the adaptive loop asks it instead of testing names. Built-ins (recovery,
// residual) register in register_adaptivity; plugins add theirs to Registries::error_estimators.
#pragma once

#include <memory>
#include <string>

#include "adaptivity/estimate/error_estimate.hpp"
#include "framework/assembly/static_elasticity.hpp"
#include "framework/field/field.hpp"
#include "framework/mesh/mesh.hpp"
#include "framework/plugin/registries.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

/// One solved cycle as an estimator sees it. The scheme is Gauss on the mesh cells (cell c of
/// the scheme is mesh cell c), of a degree that integrates the estimate's integrands.
struct EstimatorInput {
  const Mesh<2>& mesh;
  const Field<2>& field;
  const QuadratureScheme<2>& scheme;
  const ElasticityProblem<2>& problem;
  const MethodInfo& method;
  ElasticModel model;
};

class ErrorEstimator {
 public:
  ErrorEstimator() = default;
  ErrorEstimator(const ErrorEstimator&) = delete;
  ErrorEstimator& operator=(const ErrorEstimator&) = delete;
  virtual ~ErrorEstimator() = default;

  [[nodiscard]] virtual std::string name() const = 0;
  /// Why this estimator cannot serve `method` ("" when it can): the loop and the scene
  /// reading turn a refusal into an InputError on the estimator key.
  [[nodiscard]] virtual std::string refusal(const MethodInfo& method) const {
    (void)method;
    return {};
  }
  /// InputError for a mesh or model the estimator is not written for.
  [[nodiscard]] virtual ErrorEstimate estimate(const EstimatorInput& input) const = 0;
};

}  // namespace xefg
