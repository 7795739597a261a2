#include "meshfree/sph/reference_bonds.hpp"

#include "meshfree/kernels/sph_kernel.hpp"
#include "meshfree/sph/neighbour_list.hpp"

namespace xefg {

template <int dim>
void ReferenceBonds<dim>::build(std::span<const double> x0, std::span<const double> h0, std::span<const double> v0,
                                std::span<const int> group, KernelType kernel, ThreadPool& pool) {
  const std::size_t n = h0.size();
  NeighbourList<dim> list;
  list.build(x0, h0, support_per_h(kernel), pool);
  const auto X = [&](Index i) { return Eigen::Map<const Vec<dim>>(x0.data() + static_cast<std::size_t>(dim * i)); };
  start_.assign(n + 1, 0);
  bonds_.clear();
  correction_.assign(n, Mat<dim>::Identity());
  volume_.assign(v0.begin(), v0.end());
  with_kernel(kernel, [&](auto k) {
    const SphKernel<dim, decltype(k)::value> W;
    for (std::size_t u = 0; u < n; ++u) {
      const auto i = static_cast<Index>(u);
      if (group[u] >= 0) {
        Mat<dim> moment = Mat<dim>::Zero();
        for (const Index j : list.of(i)) {
          if (group[static_cast<std::size_t>(j)] != group[u]) continue;
          const Vec<dim> Xij = X(i) - X(j);
          const auto kv = W(Xij.norm(), 0.5 * (h0[u] + h0[static_cast<std::size_t>(j)]));
          if (kv.w <= 0.0) continue;
          bonds_.push_back({j, Xij, kv.w, kv.f});
          moment -= v0[static_cast<std::size_t>(j)] * (kv.f * Xij) * Xij.transpose();  // Σ V_j ∇W ⊗ (X_j − X_i)
        }
        // A particle with too few bonds for a full-rank moment keeps the plain gradient.
        if (std::abs(moment.determinant()) > 1e-3) correction_[u] = moment.inverse();
      }
      start_[u + 1] = bonds_.size();
    }
  });
  // Bodies: connected components of the bonds (union–find with path halving).
  std::vector<Index> parent(n);
  for (std::size_t u = 0; u < n; ++u) parent[u] = static_cast<Index>(u);
  const auto root = [&](Index i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  for (std::size_t u = 0; u < n; ++u)
    for (const Bond& b : of(static_cast<Index>(u)))
      parent[static_cast<std::size_t>(root(static_cast<Index>(u)))] = root(b.j);
  body_.assign(n, -1);
  std::vector<int> id(n, -1);
  n_bodies_ = 0;
  for (std::size_t u = 0; u < n; ++u) {
    if (group[u] < 0) continue;
    auto& r = id[static_cast<std::size_t>(root(static_cast<Index>(u)))];
    if (r < 0) r = static_cast<int>(n_bodies_++);
    body_[u] = r;
  }
}

template <int dim>
Mat<dim> ReferenceBonds<dim>::deformation_gradient(Index i, const double* x) const {
  const Eigen::Map<const Vec<dim>> xi(x + dim * i);
  Mat<dim> F = Mat<dim>::Zero();
  for (const Bond& b : of(i)) {
    const Eigen::Map<const Vec<dim>> xj(x + dim * b.j);
    F += volume_[static_cast<std::size_t>(b.j)] * (xj - xi) * (b.f * b.X).transpose();
  }
  return F * correction(i).transpose();  // (x_j − x_i) ⊗ L0_i ∇W0_ij
}

template <int dim>
std::size_t ReferenceBonds<dim>::memory_bytes() const {
  return start_.size() * sizeof(std::size_t) + bonds_.size() * sizeof(Bond) + correction_.size() * sizeof(Mat<dim>) +
         body_.size() * sizeof(int) + volume_.size() * sizeof(double);
}

template class ReferenceBonds<2>;
template class ReferenceBonds<3>;

}  // namespace xefg
