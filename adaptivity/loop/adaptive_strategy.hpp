// The interface of an adaptive strategy: how one cycle's estimate turns into the next cycle's
// mesh (h: bisect the marked cells; uniform: bisect every cell; r: move the same nodes towards
// the error). Built-ins register in register_adaptivity; plugins add theirs to
// Registries::adaptive_strategies, selected by [adaptivity] strategy = "<name>".
// Invariant: adapt returns a conforming triangle mesh of the same domain and boundary names.
#pragma once

#include <string>
#include <vector>

#include "adaptivity/estimate/error_estimate.hpp"
#include "adaptivity/mark/marker.hpp"
#include "adaptivity/refine/longest_edge_bisection.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

/// What a strategy needs from the scene besides its own [adaptivity] keys.
struct AdaptContext {
  int method_order = 1;                 ///< p of the method (the relocation's weight exponent)
  BoundaryProjection project_boundary;  ///< new boundary nodes onto curved boundaries (empty: none)
};

class AdaptiveStrategy {
 public:
  AdaptiveStrategy() = default;
  AdaptiveStrategy(const AdaptiveStrategy&) = delete;
  AdaptiveStrategy& operator=(const AdaptiveStrategy&) = delete;
  virtual ~AdaptiveStrategy() = default;

  [[nodiscard]] virtual std::string name() const = 0;
  /// The cells this strategy refines (one flag per cell; written as the cycle's "marked").
  [[nodiscard]] virtual std::vector<char> mark(const ErrorEstimate& estimate, const Marker& marker) const = 0;
  /// The next cycle's mesh from this one, its estimate and mark's flags.
  [[nodiscard]] virtual Mesh<2> adapt(const Mesh<2>& mesh, const ErrorEstimate& estimate,
                                      const std::vector<char>& marked) const = 0;
};

}  // namespace xefg
