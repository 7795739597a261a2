#include "framework/assembly/linear_elasticity.hpp"

#include "framework/core/error.hpp"
#include "framework/core/simd.hpp"
#include "framework/materials/kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace xefg {

template <int dim>
LinearElasticity<dim>::LinearElasticity(ElasticModel model, const IsotropicElastic& material)
    : model_(model), D_(material.stiffness(model)) {
  if (model_dim(model) != dim)
    throw InputError("elastic model " + to_string(model) + " needs a " + std::to_string(model_dim(model)) + "D scene");
}

namespace {

// Many shapes per cell (meshfree supports). Without the φ/r term B_a = Σ_k E_k ∂_kφ_a with
// constant E_k, so
//   K_ab = Σ_q w_q B_aᵀ D B_b = Σ_{k,l} G_kl(a, b) E_kᵀ D E_l,
//   G_kl(a, b) = Σ_q w_q ∂_kφ_a(x_q) ∂_lφ_b(x_q)
// (the gradient moments of the cell). For each pair of shapes b, b + 1 and each block of L
// shapes a, a + 1, ... (the SIMD lanes, L = 2 or 4; blocks that start at a ≤ b) the dim²
// moments of the 2 L (a, b) combinations are summed over the points in registers and turned
// into the dim × dim blocks K_ab, stored whole (the lanes a > b included); then every block
// below the diagonal is set from the one above (K_ba = K_abᵀ, exactly). Both operands are
// interleaved so that one base pointer each serves all components (few general registers in
// the point loop); the b operand is stored L times when L = 2 (an SSE2 broadcast from memory
// costs two instructions), once when L = 4 (vbroadcastsd).
template <class K, int L, int dim = K::dim>
[[gnu::always_inline]] inline void add_by_gradient_moments(const PointValues<dim>& pv,
                                                           const Eigen::Matrix<double, K::ns, K::ns>& D, MatrixRef ke) {
  using Lanes = simd::Pack<L>;
  constexpr int copies = L == 2 ? 2 : 1;  // of each b operand
  const int n = pv.n_shapes();
  const int nq = pv.n_points();
  const int n_pad = (n + L - 1) / L * L;  // whole lane blocks and b pairs (the pad is zero)
  struct Scratch {
    std::vector<double> grad;      // ∂_kφ_a(x_q) at [(q · dim + k) · n_pad + a]
    std::vector<double> weighted;  // w_q ∂_lφ_b(x_q) at [copies (((b / 2) · nq + q) · 2 dim + dim (b % 2) + l)] + 0..
  };
  thread_local Scratch tls;
  Scratch& sc = tls;
  const auto grads = pv.gradients();
  sc.grad.resize(static_cast<std::size_t>(n_pad * nq * dim));
  sc.weighted.resize(static_cast<std::size_t>(copies * n_pad * nq * dim));
  for (int q = 0; q < nq; ++q) {
    const double* gq = grads.data()[static_cast<std::size_t>(q) * static_cast<std::size_t>(n)].data();
    double* g = sc.grad.data() + static_cast<std::size_t>(q * dim * n_pad);
    int a = 0;
    if constexpr (dim == 2) {  // de-interleave L gradients at a time
      for (; a + L <= n; a += L) {
        Lanes lo, hi;
        simd::load<L>(lo, gq + 2 * a);
        simd::load<L>(hi, gq + 2 * a + L);
        Lanes x, y;
        if constexpr (L == 4) {
          x = __builtin_shufflevector(lo, hi, 0, 2, 4, 6);
          y = __builtin_shufflevector(lo, hi, 1, 3, 5, 7);
        } else {
          x = __builtin_shufflevector(lo, hi, 0, 2);
          y = __builtin_shufflevector(lo, hi, 1, 3);
        }
        simd::store<L>(g + a, x);
        simd::store<L>(g + n_pad + a, y);
      }
    }
    for (; a < n; ++a)
      for (int k = 0; k < dim; ++k) g[k * n_pad + a] = gq[dim * a + k];
    for (; a < n_pad; ++a)
      for (int k = 0; k < dim; ++k) g[k * n_pad + a] = 0.0;
  }
  double* c = sc.weighted.data();  // written in storage order
  for (int b0 = 0; b0 < n; b0 += 2)
    for (int q = 0; q < nq; ++q) {
      const double w = pv.JxW(q);
      const double* gq = grads.data()[static_cast<std::size_t>(q) * static_cast<std::size_t>(n)].data();
      const int valid = dim * std::clamp(n - b0, 0, 2);  // gradient components of b0, b0 + 1 present
      for (int e = 0; e < 2 * dim; ++e, c += copies) {
        const double v = e < valid ? w * gq[dim * b0 + e] : 0.0;
        for (int t = 0; t < copies; ++t) c[t] = v;
      }
    }
  std::array<std::array<Eigen::Matrix<double, dim, dim>, dim>, dim> M;  // E_kᵀ D E_l
  std::array<typename K::B, dim> E;
  for (int k = 0; k < dim; ++k) E[k] = K::strain_operator(0.0, Vec<dim>::Unit(k), Vec<dim>::Zero());
  for (int k = 0; k < dim; ++k)
    for (int l = 0; l < dim; ++l) M[k][l] = E[k].transpose() * D * E[l];
  const Index ld = ke.outerStride();
  for (int b0 = 0; b0 < n; b0 += 2) {  // b pairs (the pad rows beyond n are never needed as b)
    const double* cb = sc.weighted.data() + static_cast<std::size_t>(copies * (b0 / 2) * nq * 2 * dim);
    for (int a0 = 0; a0 <= b0; a0 += L) {
      std::array<std::array<std::array<Lanes, dim>, dim>, 2> G;  // [h][k][l]: G_kl(a0 + lane, b0 + h)
      for (auto& gh : G)
        for (auto& row : gh)
          for (auto& v : row) v = Lanes{};
      const double* ga_q = sc.grad.data() + a0;
      const double* c_q = cb;
#pragma GCC unroll 3
      for (int q = 0; q < nq; ++q, ga_q += dim * n_pad, c_q += copies * 2 * dim) {
        std::array<Lanes, dim> ga;
        for (int k = 0; k < dim; ++k) simd::load<L>(ga[k], ga_q + k * n_pad);
        for (int h = 0; h < 2; ++h)
          for (int l = 0; l < dim; ++l) {
            const double* cp = c_q + copies * (dim * h + l);
            Lanes cv;
            if constexpr (copies == L)
              simd::load<L>(cv, cp);
            else
              simd::splat<L>(cv, *cp);
            for (int k = 0; k < dim; ++k) G[h][k][l] += ga[k] * cv;
          }
      }
      // Column (b, j) of the blocks K_ab, a = a0 + lane: rows (a, i) get Σ_kl M_kl(i, j) G_kl(a, b).
      for (int h = 0; h < 2; ++h) {
        const int b = b0 + h;
        if (b >= n) break;
        for (int j = 0; j < dim; ++j) {
          std::array<Lanes, dim> kj;  // [i], lanes a
          for (int i = 0; i < dim; ++i) {
            kj[i] = Lanes{};
            for (int k = 0; k < dim; ++k)
              for (int l = 0; l < dim; ++l) kj[i] += M[k][l](i, j) * G[h][k][l];
          }
          double* col = ke.data() + static_cast<std::ptrdiff_t>(b * dim + j) * ld + a0 * dim;
          bool stored = false;
          if constexpr (dim == 2) {
            if (a0 + L <= n) {  // rows (a0, 0), (a0, 1), (a0 + 1, 0), ... are contiguous
              Lanes first, second, v;
              simd::interleave<L>(kj[0], kj[1], first, second);
              simd::load<L>(v, col);
              simd::store<L>(col, v + first);
              simd::load<L>(v, col + L);
              simd::store<L>(col + L, v + second);
              stored = true;
            }
          }
          if (!stored)
            for (int t = 0; t < L && a0 + t < n; ++t)
              for (int i = 0; i < dim; ++i) col[t * dim + i] += kj[i][t];
        }
      }
    }
  }
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < b; ++a)
      ke.template block<dim, dim>(b * dim, a * dim) = ke.template block<dim, dim>(a * dim, b * dim).transpose();
}

}  // namespace

template <int dim>
void LinearElasticity<dim>::add_cell_matrix(const PointValues<dim>& pv, MatrixRef ke) const {
  with_kinematics<dim>(model_, [&](auto kin) {
    using K = decltype(kin);
    using B = typename K::B;
    constexpr int ns = K::ns;
    const Eigen::Matrix<double, ns, ns> D = D_.template topLeftCorner<ns, ns>();
    const int n = pv.n_shapes();
    if constexpr (K::elastic_model != ElasticModel::Axisymmetric) {
      if (n > 9) {
        if (simd::wide())
          simd::run_wide([&] { add_by_gradient_moments<K, 4>(pv, D, ke); });
        else
          add_by_gradient_moments<K, 2>(pv, D, ke);
        return;
      }
    }
    thread_local std::vector<B> b_ops;
    thread_local std::vector<Eigen::Matrix<double, ns, dim>> db_ops;
    b_ops.resize(static_cast<std::size_t>(n));
    db_ops.resize(static_cast<std::size_t>(n));
    for (int q = 0; q < pv.n_points(); ++q) {
      const double w = pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
      for (int a = 0; a < n; ++a) {
        b_ops[static_cast<std::size_t>(a)] = K::strain_operator(pv.shape(a, q), pv.grad(a, q), pv.x(q));
        db_ops[static_cast<std::size_t>(a)] = w * (D * b_ops[static_cast<std::size_t>(a)]);
      }
      // Symmetric: fill the upper block triangle, mirror afterwards.
      for (int b = 0; b < n; ++b)
        for (int a = 0; a <= b; ++a)
          ke.template block<dim, dim>(a * dim, b * dim).noalias() +=
              b_ops[static_cast<std::size_t>(a)].transpose() * db_ops[static_cast<std::size_t>(b)];
    }
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < b; ++a)
        ke.template block<dim, dim>(b * dim, a * dim) = ke.template block<dim, dim>(a * dim, b * dim).transpose();
  });
}

template class LinearElasticity<2>;
template class LinearElasticity<3>;

}  // namespace xefg
