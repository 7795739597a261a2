// Mirror (ghost) particles for symmetry planes: each real particle within reach of a subset of
// the planes gets an image reflected across all of them (x̃ = R x + b, ṽ = R v, the stress
// R S Rᵀ, ρ, e, h, mass, kind and material copied), so the kernel sums near a plane see the
// symmetric continuation and the plane carries no flux (Libersky & Petschek 1991's ghosts).
// The planes must be mutually orthogonal (a quarter or an eighth of a body), so the
// reflections commute. Invariants: the work state holds the n real particles first, in the
// particle set's layout for n + ghosts; ghosts follow in the order select() chose them.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "framework/core/types.hpp"
#include "meshfree/sph/particle_set.hpp"
#include "meshfree/sph/sph_options.hpp"

namespace xefg {

/// Why `planes` cannot be the symmetry planes of a dim-D model, with the first plane that
/// breaks it, or nothing: more than dim planes, a zero normal, two planes not orthogonal.
template <int dim>
std::optional<SphInputProblem> symmetry_planes_problem(const std::vector<WallPlane>& planes);

template <int dim>
class MirrorGhosts {
 public:
  /// The symmetry planes (unit normals computed here); InputError unless mutually orthogonal.
  void set_planes(const std::vector<WallPlane>& planes);
  [[nodiscard]] bool active() const { return !reflections_.empty(); }

  /// Chooses the ghosts from the real state y: a particle within `reach` of every plane of a
  /// subset is mirrored across that subset. Also copies the fixed data (mass, kind, material).
  void select(const double* y, const ParticleSet<dim>& particles, double reach);
  /// The work state: the real state y followed by the chosen ghosts, mirrored.
  void fill(const double* y, const StateLayout<dim>& real);

  [[nodiscard]] const double* work() const { return work_.data(); }
  [[nodiscard]] const StateLayout<dim>& layout() const { return layout_; }
  [[nodiscard]] Index n_real() const { return n_real_; }
  [[nodiscard]] Index n_ghosts() const { return static_cast<Index>(source_.size()); }
  [[nodiscard]] std::span<const double> masses() const { return mass_; }
  [[nodiscard]] std::span<const ParticleKind> kinds() const { return kind_; }
  [[nodiscard]] std::span<const int> materials() const { return material_; }

  /// Sets the ghosts' entries of a per-particle array (n real + ghosts) from their sources.
  template <class T>
  void copy_to_ghosts(std::vector<T>& a) const {
    for (std::size_t g = 0; g < source_.size(); ++g)
      a[static_cast<std::size_t>(n_real_) + g] = a[static_cast<std::size_t>(source_[g])];
  }
  /// The same for tensors, mirrored: a_ghost = R a_source Rᵀ.
  void mirror_to_ghosts(std::vector<Mat<dim>>& a) const;

 private:
  struct Reflection {
    Mat<dim> r;
    Vec<dim> b;
    std::vector<int> planes;  ///< indices of the planes it reflects across
  };
  std::vector<WallPlane> planes_;
  std::vector<Reflection> reflections_;  ///< one per non-empty subset of the planes
  std::vector<Index> source_;
  std::vector<int> reflection_;  ///< per ghost
  Index n_real_ = 0;
  StateLayout<dim> layout_;
  std::vector<double> work_, mass_;
  std::vector<ParticleKind> kind_;
  std::vector<int> material_;
};

extern template class MirrorGhosts<2>;
extern template class MirrorGhosts<3>;

}  // namespace xefg
