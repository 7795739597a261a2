// History variables at the integration points of one quadrature scheme (plastic strain,
// plastic metric, ...): flat arrays of n_values doubles per point, point-major within a cell,
// cells in scheme order, so cell c owns [cell_start[c], cell_start[c+1]) points. Two copies:
// the committed state of the last converged step, read by the integrands, and the trial state
// they write during an iteration; commit() accepts a step, revert() discards it. Remapping
// (re-discretisation) replaces the committed values through assign() on a new scheme.
#pragma once

#include <span>
#include <vector>

#include "framework/assembly/integrand.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

class QuadratureState {
 public:
  QuadratureState() = default;
  /// Sized for the scheme's cells and filled with the integrand's initial state.
  template <int dim>
  QuadratureState(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand);

  [[nodiscard]] int n_values() const { return n_values_; }
  [[nodiscard]] Index n_cells() const { return static_cast<Index>(cell_start_.size()) - 1; }
  [[nodiscard]] Index n_points() const { return cell_start_.empty() ? 0 : cell_start_.back(); }
  [[nodiscard]] Index n_points(Index c) const { return cell_start_[c + 1] - cell_start_[c]; }
  [[nodiscard]] Index first_point(Index c) const { return cell_start_[c]; }
  [[nodiscard]] std::span<const double> committed(Index c) const { return {committed_.data() + offset(c), size(c)}; }
  [[nodiscard]] std::span<double> trial(Index c) { return {trial_.data() + offset(c), size(c)}; }
  [[nodiscard]] std::span<const double> committed_point(Index p) const {
    return {committed_.data() + static_cast<std::size_t>(p) * n_values_, static_cast<std::size_t>(n_values_)};
  }
  [[nodiscard]] const std::vector<double>& committed_values() const { return committed_; }
  [[nodiscard]] std::vector<double>& committed_values() { return committed_; }
  void commit() { committed_ = trial_; }
  void revert() { trial_ = committed_; }

 private:
  [[nodiscard]] std::size_t offset(Index c) const { return static_cast<std::size_t>(cell_start_[c]) * n_values_; }
  [[nodiscard]] std::size_t size(Index c) const { return static_cast<std::size_t>(n_points(c)) * n_values_; }
  int n_values_ = 0;
  std::vector<Index> cell_start_{0};
  std::vector<double> committed_, trial_;
};

template <int dim>
QuadratureState::QuadratureState(const QuadratureScheme<dim>& scheme, const Integrand<dim>& integrand)
    : n_values_(integrand.state_size()) {
  std::vector<QuadraturePoint<dim>> points;
  cell_start_.reserve(static_cast<std::size_t>(scheme.n_cells()) + 1);
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.cell_points(c, points);
    cell_start_.push_back(cell_start_.back() + static_cast<Index>(points.size()));
  }
  committed_.assign(static_cast<std::size_t>(n_points()) * n_values_, 0.0);
  integrand.initial_state(committed_);
  trial_ = committed_;
}

}  // namespace xefg
