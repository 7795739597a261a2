#include "meshfree/efg/mls.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"

namespace xefg {
namespace {

constexpr int max_basis = 10;
using BasisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_basis, 1>;
using MomentMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, max_basis, max_basis>;

int n_basis_terms(int dim, int order) {
  if (order == 1) return dim + 1;
  return dim == 2 ? 6 : 10;
}

// p(ξ): 1, ξ_k, then (quadratic) ξ_k ξ_l for k ≤ l.
template <int dim>
void basis(const Vec<dim>& xi, int order, BasisVector& p) {
  p.resize(n_basis_terms(dim, order));
  p[0] = 1.0;
  for (int k = 0; k < dim; ++k) p[1 + k] = xi[k];
  if (order == 2) {
    int m = dim + 1;
    for (int k = 0; k < dim; ++k)
      for (int l = k; l < dim; ++l) p[m++] = xi[k] * xi[l];
  }
}

template <int dim>
std::string point_text(const Vec<dim>& x) {
  std::ostringstream os;
  os << "(" << x[0];
  for (int k = 1; k < dim; ++k) os << ", " << x[k];
  os << ")";
  return os.str();
}

}  // namespace

template <int dim>
Mls<dim>::Mls(std::vector<Vec<dim>> nodes, std::vector<Vec<dim>> radii, const MlsOptions& options)
    : nodes_(std::move(nodes)), radii_(std::move(radii)), options_(options),
      basis_size_(n_basis_terms(dim, options.basis_order)) {
  if (options.basis_order < 1 || options.basis_order > 2) throw InputError("MLS: basis_order must be 1 or 2");
  if (nodes_.empty() || nodes_.size() != radii_.size()) throw Error("MLS: need one support radius per node");
  double max_radius = 0.0;
  for (const auto& r : radii_) {
    if (!(r.minCoeff() > 0.0)) throw InputError("MLS: support radii must be > 0");
    max_radius = std::max(max_radius, r.maxCoeff());
  }
  search_ = std::make_unique<CellList<dim>>(nodes_, max_radius);
}

template <int dim>
std::unique_ptr<Mls<dim>> Mls<dim>::on_mesh_nodes(const Mesh<dim>& mesh, const MlsOptions& options) {
  std::vector<Vec<dim>> spacing(mesh.nodes.size(), Vec<dim>::Zero());
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    Vec<dim> lo = mesh.nodes[static_cast<std::size_t>(nodes[0])], hi = lo;
    for (const Index n : nodes) lo = lo.cwiseMin(mesh.nodes[static_cast<std::size_t>(n)]), hi = hi.cwiseMax(mesh.nodes[static_cast<std::size_t>(n)]);
    // Quadratic cells carry mid-nodes: the nodal spacing is half the cell extent.
    const Vec<dim> extent = (hi - lo) / static_cast<double>(cell_info(mesh.cell_type).order);
    for (const Index n : nodes) spacing[static_cast<std::size_t>(n)] = spacing[static_cast<std::size_t>(n)].cwiseMax(extent);
  }
  for (auto& s : spacing) s *= options.dilation;
  return std::make_unique<Mls<dim>>(mesh.nodes, std::move(spacing), options);
}

template <int dim>
bool Mls<dim>::weight(Index I, const Vec<dim>& x, double& w, Vec<dim>& dw) const {
  const Vec<dim> d = x - nodes_[static_cast<std::size_t>(I)];
  const Vec<dim>& rho = radii_[static_cast<std::size_t>(I)];
  if (options_.rectangular) {
    double wk[dim], dwk[dim];
    for (int k = 0; k < dim; ++k) {
      const double q = std::abs(d[k]) / rho[k];
      if (q >= 1.0) return false;
      const KernelValue v = kernel_value(options_.kernel, q);
      wk[k] = v.w;
      dwk[k] = v.dw_dq * (d[k] >= 0.0 ? 1.0 : -1.0) / rho[k];
    }
    w = 1.0;
    for (int k = 0; k < dim; ++k) w *= wk[k];
    for (int k = 0; k < dim; ++k) {
      double g = dwk[k];
      for (int l = 0; l < dim; ++l)
        if (l != k) g *= wk[l];
      dw[k] = g;
    }
    return w > 0.0;
  }
  const double r = rho.maxCoeff();
  const double dist = d.norm();
  const double q = dist / r;
  if (q >= 1.0) return false;
  const KernelValue v = kernel_value(options_.kernel, q);
  w = v.w;
  dw = dist > 0.0 ? Vec<dim>(v.dw_dq / (r * dist) * d) : Vec<dim>::Zero();
  return w > 0.0;
}

template <int dim>
void Mls<dim>::support(const Vec<dim>& x, const PointHint<dim>&, std::vector<Index>& ids) const {
  ids.clear();
  double w;
  Vec<dim> dw;
  search_->for_each_candidate(x, [&](Index I) {
    if (weight(I, x, w, dw)) ids.push_back(I);
  });
}

template <int dim>
void Mls<dim>::evaluate(const Vec<dim>& x, const PointHint<dim>&, ShapeSet<dim>& out) const {
  out.clear();
  thread_local std::vector<double> w_list;
  thread_local std::vector<Vec<dim>> dw_list;
  thread_local std::vector<BasisVector> p_list;
  w_list.clear();
  dw_list.clear();
  double w;
  Vec<dim> dw;
  double scale = 0.0;
  search_->for_each_candidate(x, [&](Index I) {
    if (!weight(I, x, w, dw)) return;
    out.ids.push_back(I);
    w_list.push_back(w);
    dw_list.push_back(dw);
    scale = std::max(scale, radii_[static_cast<std::size_t>(I)].maxCoeff());
  });
  const int n = out.size();
  const int m = basis_size_;
  auto fail = [&](const std::string& why) {
    double rmin = 1e300, rmax = 0.0;
    for (const Index I : out.ids) rmin = std::min(rmin, radii_[static_cast<std::size_t>(I)].minCoeff()), rmax = std::max(rmax, radii_[static_cast<std::size_t>(I)].maxCoeff());
    std::ostringstream os;
    os << "MLS moment matrix is " << why << " at x = " << point_text<dim>(x) << ": " << n << " neighbour(s) for a "
       << (options_.basis_order == 1 ? "linear" : "quadratic") << " basis of " << m << " terms";
    if (n > 0) os << ", support radii in [" << rmin << ", " << rmax << "]";
    os << ". Increase the dilation (now " << options_.dilation << ") or add nodes near this point.";
    throw NumericalError(os.str());
  };
  if (n < m) fail("singular");
  // Basis shifted to x and scaled by the largest support radius there.
  const double inv_s = 1.0 / scale;
  if (static_cast<int>(p_list.size()) < n) p_list.resize(static_cast<std::size_t>(n));
  MomentMatrix A = MomentMatrix::Zero(m, m);
  std::array<MomentMatrix, dim> dA;
  for (auto& a : dA) a = MomentMatrix::Zero(m, m);
  for (int i = 0; i < n; ++i) {
    BasisVector& p = p_list[static_cast<std::size_t>(i)];
    basis<dim>((nodes_[static_cast<std::size_t>(out.ids[static_cast<std::size_t>(i)])] - x) * inv_s, options_.basis_order, p);
    const MomentMatrix ppt = p * p.transpose();
    A.noalias() += w_list[static_cast<std::size_t>(i)] * ppt;
    for (int k = 0; k < dim; ++k) dA[k].noalias() += dw_list[static_cast<std::size_t>(i)][k] * ppt;
  }
  const Eigen::LDLT<MomentMatrix> ldlt(A);
  const auto& d = ldlt.vectorD();
  const double dmax = d.cwiseAbs().maxCoeff(), dmin = d.minCoeff();
  if (ldlt.info() != Eigen::Success || !(dmin > options_.min_rcond * dmax)) fail("singular or ill-conditioned");
  // p(x) in shifted coordinates is p(0) = e_0; ∂p/∂x_k = e_{1+k} / s.
  BasisVector p0 = BasisVector::Zero(m);
  p0[0] = 1.0;
  const BasisVector gamma = ldlt.solve(p0);
  std::array<BasisVector, dim> dgamma;
  for (int k = 0; k < dim; ++k) {
    BasisVector dp = BasisVector::Zero(m);
    dp[1 + k] = inv_s;
    dgamma[k] = ldlt.solve(dp - dA[k] * gamma);
  }
  out.values.resize(static_cast<std::size_t>(n));
  out.grads.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const BasisVector& p = p_list[static_cast<std::size_t>(i)];
    const double gp = gamma.dot(p);
    out.values[static_cast<std::size_t>(i)] = gp * w_list[static_cast<std::size_t>(i)];
    for (int k = 0; k < dim; ++k)
      out.grads[static_cast<std::size_t>(i)][k] =
          dgamma[k].dot(p) * w_list[static_cast<std::size_t>(i)] + gp * dw_list[static_cast<std::size_t>(i)][k];
  }
}

template class Mls<2>;
template class Mls<3>;

}  // namespace xefg
