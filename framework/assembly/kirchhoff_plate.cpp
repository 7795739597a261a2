#include "framework/assembly/kirchhoff_plate.hpp"

#include <array>
#include <vector>

namespace xefg {

std::string to_string(SlopeCondition condition) {
  return condition == SlopeCondition::Nitsche ? "nitsche" : "lagrange";
}

double PlateSection::bending_stiffness() const {
  return E * thickness * thickness * thickness / (12.0 * (1.0 - nu * nu));
}

Eigen::Matrix3d PlateSection::bending_matrix() const {
  Eigen::Matrix3d d;
  d << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return bending_stiffness() * d;
}

void KirchhoffPlate::add_cell_matrix(const PointValues<2>& pv, MatrixRef ke) const {
  // ke += Σ_q JxW Bᵀ D_b B with B's column i = κ(φ_i); B reused across cells (per thread).
  const int n = pv.n_shapes();
  thread_local Eigen::Matrix<double, 3, Eigen::Dynamic> b, db;
  b.resize(3, n);
  db.resize(3, n);
  for (int q = 0; q < pv.n_points(); ++q) {
    for (int i = 0; i < n; ++i) b.col(i) = plate_curvature(pv, i, q);
    db.noalias() = (pv.JxW(q) * d_) * b;
    ke.noalias() += b.transpose() * db;
  }
}

double PlateSlopeNitsche::moment_nn(const PointValues<2>& pv, int i, int q) const {
  const Vec<2>& n = pv.point(q).normal;
  const Mat<2>& h = pv.hessian(i, q);
  return d_ * ((1.0 - nu_) * n.dot(h * n) + nu_ * h.trace());
}

namespace {
// The facet's length: the weights of its points (one integration cell per facet).
double facet_length(const PointValues<2>& pv) {
  double h = 0.0;
  for (int q = 0; q < pv.n_points(); ++q) h += pv.JxW(q);
  return h;
}
}  // namespace

void PlateSlopeNitsche::add_cell_matrix(const PointValues<2>& pv, MatrixRef ke) const {
  const double penalty = beta_ * d_ / facet_length(pv);
  const int n = pv.n_shapes();
  thread_local std::vector<double> slope, moment;
  slope.resize(static_cast<std::size_t>(n));
  moment.resize(static_cast<std::size_t>(n));
  for (int q = 0; q < pv.n_points(); ++q) {
    for (int i = 0; i < n; ++i) {
      slope[static_cast<std::size_t>(i)] = pv.grad(i, q).dot(pv.point(q).normal);
      moment[static_cast<std::size_t>(i)] = moment_nn(pv, i, q);
    }
    const double w = pv.JxW(q);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
        ke(a, b) += w * (-moment[ua] * slope[ub] - slope[ua] * moment[ub] + penalty * slope[ua] * slope[ub]);
      }
  }
}

void PlateSlopeNitsche::add_cell_vector(const PointValues<2>& pv, VectorRef fe) const {
  if (!slope_) return;
  const double penalty = beta_ * d_ / facet_length(pv);
  for (int q = 0; q < pv.n_points(); ++q) {
    const double g = slope_(pv.x(q));
    if (g == 0.0) continue;
    const double w = pv.JxW(q);
    for (int i = 0; i < pv.n_shapes(); ++i)
      fe[i] += w * g * (-moment_nn(pv, i, q) + penalty * pv.grad(i, q).dot(pv.point(q).normal));
  }
}

void PlateLoad::add_cell_vector(const PointValues<2>& pv, VectorRef fe) const {
  for (int q = 0; q < pv.n_points(); ++q) {
    const double qw = q_(pv.x(q)) * pv.JxW(q);
    if (qw == 0.0) continue;
    for (int i = 0; i < pv.n_shapes(); ++i) fe[i] += qw * pv.shape(i, q);
  }
}

}  // namespace xefg
