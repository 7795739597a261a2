#include "framework/assembly/kirchhoff_love_shell.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "framework/core/error.hpp"

namespace xefg {

Eigen::Matrix3d shell_material_matrix(const ShellSection& section, const SurfacePoint& p) {
  Mat<2> metric;
  metric << p.a[0].dot(p.a[0]), p.a[0].dot(p.a[1]), p.a[1].dot(p.a[0]), p.a[1].dot(p.a[1]);
  const Mat<2> inv = metric.inverse();  // a^αβ
  const double c = section.E / (1.0 - section.nu * section.nu), nu = section.nu;
  constexpr int alpha[3] = {0, 1, 0}, beta[3] = {0, 1, 1};  // Voigt (11, 22, 12)
  Eigen::Matrix3d C;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const int a = alpha[i], b = beta[i], g = alpha[j], d = beta[j];
      C(i, j) = c * (nu * inv(a, b) * inv(g, d) + 0.5 * (1.0 - nu) * (inv(a, g) * inv(b, d) + inv(a, d) * inv(b, g)));
    }
  return C;
}

ShellStrainOperators shell_strain_operators(const SurfacePoint& p, const Vec<2>& grad, const Mat<2>& hessian) {
  ShellStrainOperators out;
  const Vec<3>& a1 = p.a[0];
  const Vec<3>& a2 = p.a[1];
  const Vec<3>& n = p.normal;
  for (int k = 0; k < 3; ++k) {
    const Vec<3> e = Vec<3>::Unit(k);
    // Membrane: u = φ e_k, u,α = φ,α e_k.
    out.membrane(0, k) = a1[k] * grad[0];
    out.membrane(1, k) = a2[k] * grad[1];
    out.membrane(2, k) = a1[k] * grad[1] + a2[k] * grad[0];
    // Bending: κ_αβ = φ,αβ n_k + X,αβ · δa₃.
    const Vec<3> da_tilde = grad[0] * e.cross(a2) + grad[1] * a1.cross(e);
    const Vec<3> da3 = (da_tilde - n.dot(da_tilde) * n) / p.area;
    out.bending(0, k) = hessian(0, 0) * n[k] + p.second[0].dot(da3);
    out.bending(1, k) = hessian(1, 1) * n[k] + p.second[1].dot(da3);
    out.bending(2, k) = 2.0 * (hessian(0, 1) * n[k] + p.second[2].dot(da3));
  }
  return out;
}

void KirchhoffLoveShell::add_cell_matrix(const PointValues<2>& pv, MatrixRef ke) const {
  // ke += Σ_q JxW J (t B_mᵀ C B_m + t³/12 B_bᵀ C B_b), B = [B_0 … B_{n−1}] (3 columns per shape),
  // as one product ke += Mᵀ M: with C = L Lᵀ (Cholesky), the rows of M are √(JxW J t) Lᵀ B_m and
  // √(JxW J t³/12) Lᵀ B_b of every point, so the product's inner dimension is 6 n_q, not 3.
  const int n = pv.n_shapes(), nq = pv.n_points();
  thread_local Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic> m;
  m.resize(6 * nq, 3 * n);
  const double t = section_.thickness;
  for (int q = 0; q < nq; ++q) {
    const SurfacePoint p = surface_.at(pv.x(q));
    const Eigen::LLT<Eigen::Matrix3d> llt(shell_material_matrix(section_, p));
    if (llt.info() != Eigen::Success || !(pv.JxW(q) > 0.0))
      throw NumericalError(
          "KirchhoffLoveShell: the material matrix is not positive definite, or a negative "
          "quadrature weight, at the parameter point (" +
          std::to_string(pv.x(q)[0]) + ", " + std::to_string(pv.x(q)[1]) + ")");
    const Eigen::Matrix3d lt = llt.matrixU();
    const double w = pv.JxW(q) * p.area;
    const Eigen::Matrix3d membrane_factor = std::sqrt(w * t) * lt,
                          bending_factor = std::sqrt(w * t * t * t / 12.0) * lt;
    for (int i = 0; i < n; ++i) {
      const ShellStrainOperators s = shell_strain_operators(p, pv.grad(i, q), pv.hessian(i, q));
      m.block<3, 3>(6 * q, 3 * i).noalias() = membrane_factor * s.membrane;
      m.block<3, 3>(6 * q + 3, 3 * i).noalias() = bending_factor * s.bending;
    }
  }
  ke.noalias() += m.transpose() * m;
}

void ShellSurfaceLoad::add_cell_vector(const PointValues<2>& pv, VectorRef fe) const {
  for (int q = 0; q < pv.n_points(); ++q) {
    const SurfacePoint p = surface_.at(pv.x(q));
    const Vec<3> f = f_(p) * (pv.JxW(q) * p.area);
    for (int i = 0; i < pv.n_shapes(); ++i)
      for (int k = 0; k < 3; ++k) fe[3 * i + k] += f[k] * pv.shape(i, q);
  }
}

}  // namespace xefg
