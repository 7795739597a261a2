// Total-Lagrangian SPH bonds (Vignjevic, Campbell & Libersky 2000; Bonet & Lok 1999): each member
// particle's neighbours in the reference (initial) configuration, fixed for the run, with the
// reference kernel W0_ij, its gradient ∇W0_ij = f0_ij X_ij (X_ij = X_i − X_j) and the particle's
// corrected-gradient matrix L0_i = (Σ_j V0_j ∇W0_ij ⊗ (X_j − X_i))⁻¹, so that
// F_i = Σ_j V0_j (x_j − x_i) ⊗ L0_i ∇W0_ij reproduces every homogeneous deformation exactly, at
// free surfaces too. Invariants: bonds join members of one group (material) within κ h0_ij and
// are symmetric; bodies are the connected components of the bonds (−1: not a member).
#pragma once

#include <span>
#include <vector>

#include "framework/core/thread_pool.hpp"
#include "framework/core/types.hpp"
#include "meshfree/kernels/kernel.hpp"

namespace xefg {

template <int dim>
class ReferenceBonds {
 public:
  struct Bond {
    Index j;
    Vec<dim> X;  ///< X_i − X_j in the reference configuration
    double w;    ///< W0_ij
    double f;    ///< (1/r) ∂W0/∂r: ∇_i W0_ij = f X
  };

  /// Bonds of the particles with group[i] ≥ 0 to those of the same group, at reference positions
  /// x0 (dim per particle), smoothing lengths h0 and volumes v0 (W at h0_ij = (h0_i + h0_j)/2).
  void build(std::span<const double> x0, std::span<const double> h0, std::span<const double> v0,
             std::span<const int> group, KernelType kernel, ThreadPool& pool);

  [[nodiscard]] std::span<const Bond> of(Index i) const {
    const auto u = static_cast<std::size_t>(i);
    return {bonds_.data() + start_[u], bonds_.data() + start_[u + 1]};
  }
  [[nodiscard]] int body(Index i) const { return body_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] bool member(Index i) const { return body(i) >= 0; }
  [[nodiscard]] const Mat<dim>& correction(Index i) const { return correction_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] double volume(Index i) const { return volume_[static_cast<std::size_t>(i)]; }
  [[nodiscard]] Index n_bodies() const { return n_bodies_; }
  [[nodiscard]] std::size_t n_bonds() const { return bonds_.size(); }
  [[nodiscard]] std::size_t memory_bytes() const;

  /// F_i at the current positions x (dim per particle, the same order as the build).
  [[nodiscard]] Mat<dim> deformation_gradient(Index i, const double* x) const;

 private:
  std::vector<std::size_t> start_;
  std::vector<Bond> bonds_;
  std::vector<Mat<dim>> correction_;
  std::vector<int> body_;
  std::vector<double> volume_;
  Index n_bodies_ = 0;
};

extern template class ReferenceBonds<2>;
extern template class ReferenceBonds<3>;

}  // namespace xefg
