// A linear solver of a distributed run's system, which no rank holds whole: each rank passes
// its part (the matrix and load vector of the cells and facets it integrated, in xefg's dof
// numbering and full size), and the system solved is the sum of the parts over the ranks, with
// each rank owning the rows of DofOwnership. The solution comes back whole on every rank (the
// reactions and the output need it; memory O(n) per rank, as the replicated mesh already is).
#pragma once

#include <string>
#include <utility>

#include "framework/solvers/dof_ownership.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace xefg {

struct PartitionedSystem {
  const SparseMatrix& K;  ///< this rank's part (both triangles)
  const Vector& f;        ///< this rank's part
  const DofOwnership& ownership;
  /// The near-null space (rigid_body_modes.hpp, whole, identical on every rank); empty: none.
  const Matrix& modes;
  int block_size = 1;
};

class PartitionedSolver : public LinearSolver {
 public:
  /// Σ_ranks K_r u = Σ_ranks f_r; the whole u on every rank. Collective: every rank calls it.
  /// report holds the solve's (every rank the same), its relative_residual the true one.
  virtual Vector solve_partitioned(const PartitionedSystem& system, SolveReport& report) = 0;
  /// The automatic choice's reason, copied into the reports.
  void set_selection(std::string why) { selection_ = std::move(why); }
  /// The last solve's time to build the distributed matrix and vector from the parts (the
  /// exchange of rows owned by other ranks included), before the preconditioner's set-up.
  [[nodiscard]] double distribute_seconds() const { return distribute_seconds_; }
  /// The nonzeros of the last solve's summed matrix.
  [[nodiscard]] Index global_nonzeros() const { return global_nonzeros_; }

 protected:
  std::string selection_;
  double distribute_seconds_ = 0.0;
  Index global_nonzeros_ = 0;
};

}  // namespace xefg
