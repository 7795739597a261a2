#include "apps/material_point/material_point_path.hpp"

#include <cmath>

namespace xefg::apps {

Eigen::Matrix<double, 9, 9> dual_tangent(const FiniteStrainMaterial& material, const Mat<3>& F, const double* in) {
  using D = Dual<10>;
  Mat3Of<D> Fd;
  for (int k = 0; k < 9; ++k) Fd(k / 3, k % 3) = D::variable(F(k / 3, k % 3), k);
  const Mat3Of<D> P = material.first_piola(Fd, in, nullptr);
  Eigen::Matrix<double, 9, 9> A;
  for (int c = 0; c < 9; ++c) A.row(c) = P(c / 3, c % 3).d.head<9>().transpose();
  return A;
}

Eigen::Matrix<double, 9, 9> finite_difference_tangent(const FiniteStrainMaterial& material, const Mat<3>& F,
                                                      const double* in, double h) {
  Eigen::Matrix<double, 9, 9> A;
  for (int k = 0; k < 9; ++k) {
    Mat<3> Fp = F, Fm = F;
    Fp(k / 3, k % 3) += h, Fm(k / 3, k % 3) -= h;
    const Mat<3> dP = (material.first_piola(Fp, in, nullptr) - material.first_piola(Fm, in, nullptr)) / (2.0 * h);
    for (int c = 0; c < 9; ++c) A(c, k) = dP(c / 3, c % 3);
  }
  return A;
}

namespace {

/// Newton on (F_yy, F_zz) for P_yy = P_zz = 0 at the given F_xx, from the lateral stretches of
/// F; returns the iterations, or −1 when it does not converge.
int solve_lateral_stretches(const FiniteStrainMaterial& material, Mat<3>& F, const double* in,
                            const MaterialPointOptions& o) {
  for (int it = 0; it <= o.max_iterations; ++it) {
    const Mat<3> P = material.first_piola(F, in, nullptr);
    const Vec<2> r(P(1, 1), P(2, 2));
    if (r.cwiseAbs().maxCoeff() <= o.tolerance * P.cwiseAbs().maxCoeff()) return it;
    const Eigen::Matrix<double, 9, 9> A = dual_tangent(material, F, in);
    Eigen::Matrix2d J;
    J << A(4, 4), A(4, 8), A(8, 4), A(8, 8);
    const Vec<2> delta = J.fullPivLu().solve(-r);
    if (!delta.allFinite()) return -1;
    F(1, 1) += delta[0], F(2, 2) += delta[1];
    if (!(F(1, 1) > 0.0 && F(2, 2) > 0.0)) return -1;
  }
  return -1;
}

}  // namespace

MaterialPointPath run_material_point(const FiniteStrainMaterial& material, const MaterialPointOptions& o) {
  MaterialPointPath path;
  std::vector<double> committed(static_cast<std::size_t>(material.history_size())), trial = committed;
  material.initial_history(committed);
  Mat<3> F = Mat<3>::Identity();
  for (int step = 1; step <= o.steps; ++step) {
    MaterialPointState s;
    s.stretch = 1.0 + (o.final_stretch - 1.0) * step / o.steps;
    F(0, 0) = s.stretch;
    if (o.loading == MaterialPointLoading::UniaxialStress) {
      s.iterations = solve_lateral_stretches(material, F, committed.data(), o);
      if (s.iterations < 0) {
        path.failure = "the lateral stretches did not converge at stretch " + std::to_string(s.stretch);
        return path;
      }
    }
    const Mat<3> P = material.first_piola(F, committed.data(), trial.data());
    if (!P.allFinite()) {
      path.failure = "the stress is not finite at stretch " + std::to_string(s.stretch);
      return path;
    }
    const Eigen::Matrix<double, 9, 9> dual = dual_tangent(material, F, committed.data());
    const Eigen::Matrix<double, 9, 9> fd = finite_difference_tangent(material, F, committed.data(), o.fd_step);
    s.tangent_deviation = (dual - fd).cwiseAbs().maxCoeff() / dual.cwiseAbs().maxCoeff();
    s.principal_stretches = F.diagonal();
    s.cauchy = P * F.transpose() / F.determinant();
    committed = trial;
    s.history = committed;
    path.states.push_back(std::move(s));
  }
  return path;
}

}  // namespace xefg::apps
