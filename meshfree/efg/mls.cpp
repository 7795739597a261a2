#include "meshfree/efg/mls.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "framework/core/error.hpp"

namespace xefg {
namespace {

constexpr int search_reach = 2;  // bins of half the largest support radius
constexpr int max_basis = 10;
using BasisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, max_basis, 1>;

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
    : nodes_(std::move(nodes)),
      radii_(std::move(radii)),
      options_(options),
      basis_size_(n_basis_terms(dim, options.basis_order)) {
  if (options.basis_order < 1 || options.basis_order > 2) throw InputError("MLS: basis_order must be 1 or 2");
  if (nodes_.empty() || nodes_.size() != radii_.size()) throw Error("MLS: need one support radius per node");
  double max_radius = 0.0;
  for (const auto& r : radii_) {
    if (!(r.minCoeff() > 0.0)) throw InputError("MLS: support radii must be > 0");
    max_radius = std::max(max_radius, r.maxCoeff());
  }
  inv_radii_.reserve(radii_.size());
  for (const auto& r : radii_) inv_radii_.push_back(r.cwiseInverse());
  // Bins of half the largest radius, searched two bins deep: fewer candidates per query.
  search_ = std::make_unique<CellList<dim>>(nodes_, 0.5 * max_radius);
}

template <int dim>
std::unique_ptr<Mls<dim>> Mls<dim>::on_mesh_nodes(const Mesh<dim>& mesh, const MlsOptions& options) {
  std::vector<Vec<dim>> spacing(mesh.nodes.size(), Vec<dim>::Zero());
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto nodes = mesh.cell_nodes(c);
    Vec<dim> lo = mesh.nodes[static_cast<std::size_t>(nodes[0])], hi = lo;
    for (const Index n : nodes)
      lo = lo.cwiseMin(mesh.nodes[static_cast<std::size_t>(n)]),
      hi = hi.cwiseMax(mesh.nodes[static_cast<std::size_t>(n)]);
    // Quadratic cells carry mid-nodes: the nodal spacing is half the cell extent.
    const Vec<dim> extent = (hi - lo) / static_cast<double>(cell_info(mesh.cell_type).order);
    for (const Index n : nodes)
      spacing[static_cast<std::size_t>(n)] = spacing[static_cast<std::size_t>(n)].cwiseMax(extent);
  }
  for (auto& s : spacing) s *= options.dilation;
  return std::make_unique<Mls<dim>>(mesh.nodes, std::move(spacing), options);
}

template <int dim>
bool Mls<dim>::weight(Index I, const Vec<dim>& x, double& w, Vec<dim>& dw) const {
  const Vec<dim> d = x - nodes_[static_cast<std::size_t>(I)];
  const Vec<dim>& inv_rho = inv_radii_[static_cast<std::size_t>(I)];
  if (options_.rectangular) {
    double wk[dim], dwk[dim];
    for (int k = 0; k < dim; ++k) {
      const double q = std::abs(d[k]) * inv_rho[k];
      if (q >= 1.0) return false;
      const KernelValue v = kernel_value(options_.kernel, q);
      wk[k] = v.w;
      dwk[k] = v.dw_dq * (d[k] >= 0.0 ? 1.0 : -1.0) * inv_rho[k];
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
  const double r = radii_[static_cast<std::size_t>(I)].maxCoeff();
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
  search_->for_each_candidate(
      x,
      [&](Index I) {
        if (weight(I, x, w, dw)) ids.push_back(I);
      },
      search_reach);
}

template <int dim>
void Mls<dim>::fail(const Vec<dim>& x, const ShapeSet<dim>& out, const std::string& why) const {
  double rmin = 1e300, rmax = 0.0;
  for (const Index I : out.ids) {
    rmin = std::min(rmin, radii_[static_cast<std::size_t>(I)].minCoeff());
    rmax = std::max(rmax, radii_[static_cast<std::size_t>(I)].maxCoeff());
  }
  std::ostringstream os;
  os << "MLS moment matrix is " << why << " at x = " << point_text<dim>(x) << ": " << out.size()
     << " neighbour(s) for a " << (options_.basis_order == 1 ? "linear" : "quadratic") << " basis of " << basis_size_
     << " terms";
  if (out.size() > 0) os << ", support radii in [" << rmin << ", " << rmax << "]";
  os << ". Increase the dilation (now " << options_.dilation << ") or add nodes near this point.";
  throw NumericalError(os.str());
}

template <int dim>
template <int M>
void Mls<dim>::evaluate_fixed(const Vec<dim>& x, ShapeSet<dim>& out) const {
  using P = Eigen::Matrix<double, M, 1>;
  using A = Eigen::Matrix<double, M, M>;
  struct Scratch {
    std::vector<double> w;
    std::vector<Vec<dim>> dw;
    std::vector<P> p;
  };
  thread_local Scratch tls;
  Scratch& sc = tls;  // one TLS look-up per call (the library is PIC)
  out.clear();
  sc.w.clear();
  sc.dw.clear();
  double w;
  Vec<dim> dw;
  double scale = 0.0;
  search_->for_each_candidate(
      x,
      [&](Index I) {
        if (!weight(I, x, w, dw)) return;
        out.ids.push_back(I);
        sc.w.push_back(w);
        sc.dw.push_back(dw);
        scale = std::max(scale, radii_[static_cast<std::size_t>(I)].maxCoeff());
      },
      search_reach);
  const int n = out.size();
  if (n < M) fail(x, out, "singular");
  // Basis shifted to x and scaled by the largest support radius there; only the upper
  // triangles of A and ∂A are accumulated (symmetric), then mirrored.
  const double inv_s = 1.0 / scale;
  if (static_cast<int>(sc.p.size()) < n) sc.p.resize(static_cast<std::size_t>(n));
  A a = A::Zero();
  std::array<A, dim> da;
  for (auto& m : da) m.setZero();
  BasisVector tmp;
  for (int i = 0; i < n; ++i) {
    basis<dim>((nodes_[static_cast<std::size_t>(out.ids[static_cast<std::size_t>(i)])] - x) * inv_s,
               options_.basis_order, tmp);
    P& p = sc.p[static_cast<std::size_t>(i)];
    p = tmp;
    const double wi = sc.w[static_cast<std::size_t>(i)];
    const Vec<dim>& dwi = sc.dw[static_cast<std::size_t>(i)];
    for (int c = 0; c < M; ++c)
      for (int r = 0; r <= c; ++r) {
        const double pp = p[r] * p[c];
        a(r, c) += wi * pp;
        for (int k = 0; k < dim; ++k) da[k](r, c) += dwi[k] * pp;
      }
  }
  a.template triangularView<Eigen::StrictlyLower>() = a.transpose();
  for (auto& m : da) m.template triangularView<Eigen::StrictlyLower>() = m.transpose();
  const Eigen::LDLT<A> ldlt(a);
  const auto& d = ldlt.vectorD();
  const double dmax = d.cwiseAbs().maxCoeff(), dmin = d.minCoeff();
  if (ldlt.info() != Eigen::Success || !(dmin > options_.min_rcond * dmax)) fail(x, out, "singular or ill-conditioned");
  // p(x) in shifted coordinates is p(0) = e_0; ∂p/∂x_k = e_{1+k} / s.
  const P gamma = ldlt.solve(P::Unit(0));
  std::array<P, dim> dgamma;
  for (int k = 0; k < dim; ++k) dgamma[k] = ldlt.solve(P::Unit(1 + k) * inv_s - da[k] * gamma);
  out.values.resize(static_cast<std::size_t>(n));
  out.grads.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const P& p = sc.p[static_cast<std::size_t>(i)];
    const double wi = sc.w[static_cast<std::size_t>(i)];
    const double gp = gamma.dot(p);
    out.values[static_cast<std::size_t>(i)] = gp * wi;
    for (int k = 0; k < dim; ++k)
      out.grads[static_cast<std::size_t>(i)][k] = dgamma[k].dot(p) * wi + gp * sc.dw[static_cast<std::size_t>(i)][k];
  }
}

template <int dim>
void Mls<dim>::evaluate(const Vec<dim>& x, const PointHint<dim>&, ShapeSet<dim>& out) const {
  if (options_.basis_order == 1) {
    evaluate_fixed<dim + 1>(x, out);
  } else {
    evaluate_fixed<dim == 2 ? 6 : 10>(x, out);
  }
}

template class Mls<2>;
template class Mls<3>;

}  // namespace xefg
