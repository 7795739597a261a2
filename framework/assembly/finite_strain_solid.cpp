// The F-bar residual and tangent. Per point q (weight w_q, measure included) with θ_q =
// (J̄/J_q)^{1/3} and P̄_q = P(θ_q F_q), the first variation of Π = Σ_q w_q W(F̄_q) is
//   δΠ = Σ_q w_q P̃_q : δF_q,   P̃_q = S_q + (Λ/W) h_q,
//   S_q = θ_q P̄_q − s_q F_q⁻ᵀ,  s_q = θ_q (P̄_q : F_q) / 3,  h_q = J_q F_q⁻ᵀ = cof F_q,
//   Λ = Σ_q w_q s_q / J̄,        W = Σ_q w_q,
// from δF̄ = θ [δF + ⅓ (δJ̄/J̄ − δJ/J) F], δJ = h : δF and δJ̄ = Σ_q w_q h_q : δF_q / W. With
// dF_q = B_q du, the tangent of the residual Σ_q w_q B_qᵀ P̃_q is
//   K = Σ_q w_q B_qᵀ (∂S_q/∂F + (Λ/W) ∂h_q/∂F) B_q + m vᵀ + v ℓᵀ,
//   v = Σ_q w_q B_qᵀ h_q / W  (dJ̄ = v·du),   m = Σ_q w_q B_qᵀ ∂S_q/∂J̄,
//   ℓ = Σ_q w_q B_qᵀ ∂s_q/∂F / J̄ + (Σ_q w_q ∂s_q/∂J̄ − Λ) v / J̄  (dΛ = ℓ·du),
// where the partial derivatives of S, s and h at fixed J̄ and at fixed F come from one dual
// evaluation per point with inputs (F components, J̄). Without the remedy P̃ = P(F).
#include "framework/assembly/finite_strain_solid.hpp"

#include <array>
#include <utility>
#include <vector>

#include "framework/assembly/cell_visitor.hpp"
#include "framework/core/dual.hpp"
#include "framework/core/error.hpp"
#include "framework/core/small_tensor.hpp"

namespace xefg {

VolumetricTreatment parse_volumetric_treatment(const std::string& name) {
  if (name == "none") return VolumetricTreatment::None;
  if (name == "f_bar") return VolumetricTreatment::CellMean;
  throw InputError("unknown volumetric treatment '" + name + "': known none, f_bar");
}

namespace {

/// The components of F that vary: 2D (xx, xy, yx, yy, zz), 3D all nine (row-major).
template <int dim>
struct FComponents {
  static constexpr int n = dim == 2 ? 5 : 9;
  static constexpr std::array<int, n> row = [] {
    std::array<int, n> r{};
    for (int c = 0; c < n; ++c) r[static_cast<std::size_t>(c)] = dim == 2 ? (c < 4 ? c / 2 : 2) : c / 3;
    return r;
  }();
  static constexpr std::array<int, n> col = [] {
    std::array<int, n> r{};
    for (int c = 0; c < n; ++c) r[static_cast<std::size_t>(c)] = dim == 2 ? (c < 4 ? c % 2 : 2) : c % 3;
    return r;
  }();
};

template <int dim>
using FVector = Eigen::Matrix<double, FComponents<dim>::n, 1>;
template <int dim>
using FMatrix = Eigen::Matrix<double, FComponents<dim>::n, FComponents<dim>::n>;

/// What one dual evaluation gives at a point.
template <int dim>
struct PointTerms {
  FVector<dim> S, dS_dJbar, ds_dF, h;
  FMatrix<dim> dS_dF, dh_dF;
  double s = 0.0, ds_dJbar = 0.0, w = 0.0;
};

template <int dim, class Tensor>
FVector<dim> components(const Tensor& t) {
  using C = FComponents<dim>;
  FVector<dim> v;
  for (int c = 0; c < C::n; ++c)
    v[c] = value_of(t(C::row[static_cast<std::size_t>(c)], C::col[static_cast<std::size_t>(c)]));
  return v;
}

template <int dim, int N>
void derivatives(const Eigen::Matrix<Dual<N>, 3, 3>& t, FMatrix<dim>& dF, FVector<dim>& dJbar) {
  using C = FComponents<dim>;
  for (int c = 0; c < C::n; ++c) {
    const auto& e = t(C::row[static_cast<std::size_t>(c)], C::col[static_cast<std::size_t>(c)]);
    for (int k = 0; k < C::n; ++k) dF(c, k) = e.d[k];
    dJbar[c] = e.d[C::n];
  }
}

/// One point's F-bar stress terms (the header's formulas) in any scalar: S = θP̄ − s F⁻ᵀ,
/// s = θ (P̄ : F) / 3, h = cof F, with θ = (J̄/J)^{1/3} and P̄ = P(θF).
template <class T>
struct FBarPoint {
  Eigen::Matrix<T, 3, 3> S, h;
  T s;
};

template <class T>
FBarPoint<T> f_bar_point(const FiniteStrainMaterial& material, const Eigen::Matrix<T, 3, 3>& F, const T& Jbar,
                         const double* in, double* out) {
  using std::cbrt;
  const T theta = cbrt(Jbar / det3(F));
  const Eigen::Matrix<T, 3, 3> P = material.first_piola(Eigen::Matrix<T, 3, 3>(F * theta), in, out);
  T s = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += P(i, j) * F(i, j);
  s *= theta / 3.0;
  return {P * theta - inverse_transpose3(F) * s, cofactor3(F), s};
}

/// The erosion bookkeeping of point q (header): W += ½ (P̃_old + P̃) : (F − F_old), then F, P̃.
template <int dim>
void record_work(const Mat<3>& F, const FVector<dim>& stress, const CellContext<dim>& ctx, int q, int ns, int nh) {
  using C = FComponents<dim>;
  const double* old = ctx.history.data() + static_cast<std::size_t>(q * ns + nh);
  double* out = ctx.trial.data() + static_cast<std::size_t>(q * ns + nh);
  double work = old[1];
  for (int c = 0; c < C::n; ++c) {
    const double f = F(C::row[static_cast<std::size_t>(c)], C::col[static_cast<std::size_t>(c)]);
    work += 0.5 * (old[2 + C::n + c] + stress[c]) * (f - old[2 + c]);
    out[2 + c] = f;
    out[2 + C::n + c] = stress[c];
  }
  out[0] = old[0];
  out[1] = work;
}

}  // namespace

template <int dim>
FiniteStrainSolid<dim>::FiniteStrainSolid(ElasticModel model, std::shared_ptr<const FiniteStrainMaterial> material,
                                          VolumetricTreatment volumetric)
    : model_(model), material_(std::move(material)), volumetric_(volumetric) {
  if (!material_) throw InputError("finite-strain solids: no material");
  if (model_dim(model) != dim || model == ElasticModel::PlaneStress)
    throw InputError("finite-strain solids: model " + to_string(model) +
                     " is not supported (plane_strain, axisymmetric or 3d)");
}

template <int dim>
void FiniteStrainSolid<dim>::initial_state(std::span<double> points) const {
  const auto n = static_cast<std::size_t>(state_size()), nh = static_cast<std::size_t>(material_->history_size());
  if (erosion_values_ == 0) {
    material_->initial_history(points);
    return;
  }
  using C = FComponents<dim>;
  for (std::size_t i = 0; i + n <= points.size(); i += n) {
    material_->initial_history(points.subspan(i, nh));
    double* e = points.data() + i + nh;
    std::fill_n(e, erosion_values_, 0.0);
    for (int c = 0; c < C::n; ++c)
      e[2 + c] = C::row[static_cast<std::size_t>(c)] == C::col[static_cast<std::size_t>(c)] ? 1.0 : 0.0;
  }
}

template <int dim>
void FiniteStrainSolid<dim>::track_erosion() {
  erosion_values_ = 2 + 2 * FComponents<dim>::n;
}

template <int dim>
bool FiniteStrainSolid<dim>::eroded(std::span<const double> point) const {
  return erosion_values_ > 0 && point[static_cast<std::size_t>(material_->history_size())] > 0.5;
}

template <int dim>
void FiniteStrainSolid<dim>::erode(std::span<double> point) const {
  point[static_cast<std::size_t>(material_->history_size())] = 1.0;
}

template <int dim>
double FiniteStrainSolid<dim>::work_density(std::span<const double> point) const {
  return erosion_values_ > 0 ? point[static_cast<std::size_t>(material_->history_size()) + 1] : 0.0;
}

template <int dim>
double FiniteStrainSolid<dim>::principal_strain(std::span<const double> point) const {
  using C = FComponents<dim>;
  Mat<3> F = Mat<3>::Identity();
  const double* f = point.data() + material_->history_size() + 2;
  for (int c = 0; c < C::n; ++c) F(C::row[static_cast<std::size_t>(c)], C::col[static_cast<std::size_t>(c)]) = f[c];
  const Eigen::SelfAdjointEigenSolver<Mat<3>> eigen(F.transpose() * F, Eigen::EigenvaluesOnly);
  return std::sqrt(eigen.eigenvalues().maxCoeff()) - 1.0;
}

template <int dim>
Mat<3> FiniteStrainSolid<dim>::deformation_gradient(const PointValues<dim>& pv, int q,
                                                    std::span<const double> u) const {
  Mat<3> F = Mat<3>::Identity();
  for (int a = 0; a < pv.n_shapes(); ++a) {
    const Vec<dim>& g = pv.grad(a, q);
    for (int i = 0; i < dim; ++i)
      for (int J = 0; J < dim; ++J) F(i, J) += u[static_cast<std::size_t>(a * dim + i)] * g[J];
    if (model_ == ElasticModel::Axisymmetric)
      F(2, 2) += u[static_cast<std::size_t>(a * dim)] * pv.shape(a, q) / pv.x(q)[0];
  }
  return F;
}

template <int dim>
void FiniteStrainSolid<dim>::add_cell(const CellContext<dim>& ctx, MatrixRef ke, VectorRef fe) const {
  using C = FComponents<dim>;
  constexpr int nF = C::n;
  using D = Dual<nF + 1>;
  using M3 = Eigen::Matrix<D, 3, 3>;
  const PointValues<dim>& pv = ctx.pv;
  const int nq = pv.n_points(), n = pv.n_shapes(), nd = n * dim;
  const bool tangent = ke.size() > 0, residual = fe.size() > 0;
  const bool axisymmetric = model_ == ElasticModel::Axisymmetric;
  const int nh = material_->history_size(), ns = state_size();
  if (erosion_values_ > 0 && eroded(ctx.history.first(static_cast<std::size_t>(ns)))) return;  // no force, no stiffness
  thread_local std::vector<PointTerms<dim>> terms;
  thread_local std::vector<Mat<3>> Fq;
  terms.resize(static_cast<std::size_t>(nq));
  Fq.resize(static_cast<std::size_t>(nq));
  double W = 0.0, WJ = 0.0;
  for (int q = 0; q < nq; ++q) {
    auto& t = terms[static_cast<std::size_t>(q)];
    Fq[static_cast<std::size_t>(q)] = deformation_gradient(pv, q, ctx.u);
    t.w = pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
    const double J = Fq[static_cast<std::size_t>(q)].determinant();
    if (!(J > 0.0)) {
      if (residual) fe.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    W += t.w;
    WJ += t.w * J;
  }
  const bool f_bar = volumetric_ == VolumetricTreatment::CellMean;
  const double Jbar = WJ / W;
  double Lambda = 0.0;
  for (int q = 0; q < nq; ++q) {
    auto& t = terms[static_cast<std::size_t>(q)];
    const Mat<3>& Fv = Fq[static_cast<std::size_t>(q)];
    const double* in = ctx.history.data() + static_cast<std::size_t>(q * ns);
    double* out = ctx.trial.data() + static_cast<std::size_t>(q * ns);
    if (!tangent) {  // the residual alone: plain doubles (explicit dynamics, forces)
      if (!f_bar) {
        t.S = components<dim>(material_->first_piola(Fv, in, out));
        continue;
      }
      const FBarPoint<double> p = f_bar_point(*material_, Fv, Jbar, in, out);
      t.S = components<dim>(p.S), t.h = components<dim>(p.h), t.s = p.s;
      Lambda += t.w * t.s;
      continue;
    }
    M3 F;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) F(i, j) = D(Fv(i, j));
    for (int c = 0; c < nF; ++c) F(C::row[static_cast<std::size_t>(c)], C::col[static_cast<std::size_t>(c)]).d[c] = 1.0;
    if (!f_bar) {
      const M3 P = material_->first_piola(F, in, out);
      t.S = components<dim>(P);
      derivatives<dim>(P, t.dS_dF, t.dS_dJbar);
      continue;
    }
    const FBarPoint<D> p = f_bar_point(*material_, F, D::variable(Jbar, nF), in, out);
    t.S = components<dim>(p.S);
    derivatives<dim>(p.S, t.dS_dF, t.dS_dJbar);
    t.h = components<dim>(p.h);
    FVector<dim> unused;
    derivatives<dim>(p.h, t.dh_dF, unused);
    t.s = p.s.v;
    t.ds_dF = p.s.d.template head<nF>();
    t.ds_dJbar = p.s.d[nF];
    Lambda += t.w * t.s;
  }
  Lambda /= Jbar;
  // B_q (nF × nd): dF_c = Σ_a ∂φ_a/∂X_J du_{a,i} for c = (i, J), and dF_zz = φ_a/R du_{a,r}.
  // The tangent Σ_q w_q B_qᵀ A_q B_q is one product of the stacked blocks (w_q B_q) and (A_q B_q),
  // nF n_q rows each, so that its inner dimension is nF n_q rather than nF per point.
  thread_local Eigen::Matrix<double, nF, Eigen::Dynamic> B;
  thread_local Matrix WB_all, AB_all;
  thread_local Vector v, m, ell;
  B.resize(nF, nd);
  if (tangent) WB_all.resize(nF * nq, nd), AB_all.resize(nF * nq, nd);
  if (f_bar) {
    v.setZero(nd), m.setZero(nd), ell.setZero(nd);
  }
  double sum_ds_dJbar = 0.0;
  for (int q = 0; q < nq; ++q) {
    const auto& t = terms[static_cast<std::size_t>(q)];
    B.setZero();
    for (int a = 0; a < n; ++a) {
      const Vec<dim>& g = pv.grad(a, q);
      for (int c = 0; c < nF; ++c) {
        const int i = C::row[static_cast<std::size_t>(c)], J = C::col[static_cast<std::size_t>(c)];
        if (J < dim) B(c, a * dim + i) = g[J];
      }
      if (axisymmetric) B(4, a * dim) = pv.shape(a, q) / pv.x(q)[0];
    }
    FVector<dim> stress = t.S;
    if (f_bar) stress += (Lambda / W) * t.h;
    if (residual) fe.noalias() += t.w * (B.transpose() * stress);
    if (erosion_values_ > 0) record_work<dim>(Fq[static_cast<std::size_t>(q)], stress, ctx, q, ns, nh);
    if (!tangent) continue;
    FMatrix<dim> A = t.dS_dF;
    if (f_bar) A += (Lambda / W) * t.dh_dF;
    WB_all.middleRows(nF * q, nF) = t.w * B;
    AB_all.middleRows(nF * q, nF).noalias() = A * B;
    if (f_bar) {
      v.noalias() += (t.w / W) * (B.transpose() * t.h);
      m.noalias() += t.w * (B.transpose() * t.dS_dJbar);
      ell.noalias() += (t.w / Jbar) * (B.transpose() * t.ds_dF);
      sum_ds_dJbar += t.w * t.ds_dJbar;
    }
  }
  if (tangent) ke.noalias() += WB_all.transpose() * AB_all;
  if (tangent && f_bar) {
    ell += ((sum_ds_dJbar - Lambda) / Jbar) * v;
    ke.noalias() += m * v.transpose() + v * ell.transpose();
  }
}

template <int dim>
void FiniteStrainSolid<dim>::modified_gradients(const CellContext<dim>& ctx, std::vector<Mat<3>>& out) const {
  const PointValues<dim>& pv = ctx.pv;
  const int nq = pv.n_points();
  out.resize(static_cast<std::size_t>(nq));
  double W = 0.0, WJ = 0.0;
  for (int q = 0; q < nq; ++q) {
    out[static_cast<std::size_t>(q)] = deformation_gradient(pv, q, ctx.u);
    const double w = pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
    W += w;
    WJ += w * out[static_cast<std::size_t>(q)].determinant();
  }
  if (volumetric_ == VolumetricTreatment::CellMean)
    for (auto& F : out) F *= std::cbrt(WJ / W / F.determinant());
}

template <int dim>
void FiniteStrainSolid<dim>::cauchy_stress(const CellContext<dim>& ctx, std::vector<Mat<3>>& out) const {
  modified_gradients(ctx, out);
  const auto ns = static_cast<std::size_t>(state_size());
  for (std::size_t q = 0; q < out.size(); ++q) {
    const Mat<3> F = out[q];
    const Mat<3> tau = material_->first_piola(F, ctx.history.data() + q * ns, nullptr) * F.transpose();
    out[q] = tau / F.determinant();
  }
}

template <int dim>
void FiniteStrainSolid<dim>::current_configuration_state(const CellContext<dim>& ctx, std::vector<double>& out) const {
  std::vector<Mat<3>> F;
  modified_gradients(ctx, F);
  const auto ns = static_cast<std::size_t>(state_size()), nh = static_cast<std::size_t>(material_->history_size());
  out.resize(F.size() * ns);
  for (std::size_t q = 0; q < F.size(); ++q) {
    material_->current_configuration_history(F[q], ctx.history.data() + q * ns, out.data() + q * ns);
    std::copy_n(ctx.history.data() + q * ns + nh, ns - nh, out.data() + q * ns + nh);  // erosion bookkeeping
  }
}

template <int dim>
double deformed_volume(const FiniteStrainSolid<dim>& solid, const QuadratureScheme<dim>& scheme,
                       const Approximation<dim>& approximation, const DofMap& dofs, const Vector& u) {
  double volume = 0.0;
  for_each_cell_context(scheme, approximation, dofs, u, nullptr, [&](const CellContext<dim>& ctx) {
    for (int q = 0; q < ctx.pv.n_points(); ++q)
      volume += ctx.pv.JxW(q) * measure_factor(solid.model(), ctx.pv.x(q)[0]) *
                solid.deformation_gradient(ctx.pv, q, ctx.u).determinant();
  });
  return volume;
}

template class FiniteStrainSolid<2>;
template class FiniteStrainSolid<3>;
template double deformed_volume<2>(const FiniteStrainSolid<2>&, const QuadratureScheme<2>&, const Approximation<2>&,
                                   const DofMap&, const Vector&);
template double deformed_volume<3>(const FiniteStrainSolid<3>&, const QuadratureScheme<3>&, const Approximation<3>&,
                                   const DofMap&, const Vector&);

}  // namespace xefg
