#include "framework/assembly/essential_bc.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "framework/core/error.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {

BcMethod parse_bc_method(const std::string& name) {
  if (name == "direct") return BcMethod::Direct;
  if (name == "penalty") return BcMethod::Penalty;
  if (name == "nitsche") return BcMethod::Nitsche;
  if (name == "lagrange") return BcMethod::Lagrange;
  throw InputError("unknown essential-BC method '" + name + "'; known: direct, lagrange, nitsche, penalty");
}

std::string to_string(BcMethod method) {
  switch (method) {
    case BcMethod::Direct: return "direct";
    case BcMethod::Penalty: return "penalty";
    case BcMethod::Nitsche: return "nitsche";
    case BcMethod::Lagrange: return "lagrange";
  }
  return "?";
}

namespace {

template <int dim>
void impose_direct(const std::vector<DirichletCondition<dim>>& conditions, const Mesh<dim>& mesh,
                   const Assembler<dim>& assembler, LinearSystem& sys) {
  const Approximation<dim>& approx = assembler.approximation();
  if (!approx.is_interpolating())
    throw InputError("essential BC method 'direct' needs an interpolating basis, but '" + approx.name() +
                     "' is not; use lagrange, penalty or nitsche");
  if (approx.n_basis() != mesh.n_nodes())
    throw InputError("essential BC method 'direct': the boundary mesh is not the approximation's mesh");
  const DofMap& dofs = assembler.dofs();
  std::vector<double> value(static_cast<std::size_t>(sys.K.rows()), 0.0);
  std::vector<char> fixed(static_cast<std::size_t>(sys.K.rows()), 0);
  for (const auto& c : conditions)
    for (const Index node : mesh.boundary_nodes(c.boundary)) {
      const Vec<dim> g = c.value(mesh.nodes[static_cast<std::size_t>(node)]);
      for (int k = 0; k < dim; ++k)
        if (c.mask.on[static_cast<std::size_t>(k)]) {
          const auto d = static_cast<std::size_t>(dofs.dof(node, k));
          fixed[d] = 1;
          value[d] = g[k];
        }
    }
  double scale = 0.0;
  for (Index j = 0; j < sys.K.rows(); ++j) scale += std::abs(sys.K.coeff(j, j));
  scale /= static_cast<double>(std::max<Index>(1, sys.K.rows()));
  // f -= K(:, c) g_c for the free rows, then zero rows and columns of the fixed dofs.
  Vector g = Eigen::Map<const Vector>(value.data(), static_cast<Index>(value.size()));
  sys.f -= sys.K * g;
  for (Index j = 0; j < sys.K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(sys.K, j); it; ++it)
      if (fixed[static_cast<std::size_t>(it.row())] || fixed[static_cast<std::size_t>(j)])
        it.valueRef() = (it.row() == j) ? scale : 0.0;
  for (std::size_t d = 0; d < fixed.size(); ++d)
    if (fixed[d]) sys.f[static_cast<Index>(d)] = scale * value[d];
}

template <int dim>
void impose_lagrange(const std::vector<DirichletCondition<dim>>& conditions, const BcOptions& options,
                     ElasticModel model, const Mesh<dim>& mesh, const Assembler<dim>& assembler, LinearSystem& sys) {
  const Approximation<dim>& approx = assembler.approximation();
  const DofMap& dofs = assembler.dofs();
  const Index n_field = sys.K.rows();
  std::vector<Eigen::Triplet<double, Index>> g_triplets;
  std::vector<double> q;
  Index n_mult = 0;
  PointValues<dim> pv(approx.n_basis());
  const CellType ft = face_type(mesh.cell_type);
  const int n_face_nodes = cell_info(ft).n_nodes;
  // One multiplier per (boundary node, constrained component), shared by all conditions
  // that constrain it: a corner on two fixed edges gets one row (the sum of both edges'
  // integrals), so G keeps full row rank.
  std::map<std::pair<Index, int>, Index> multiplier_of;
  for (const auto& c : conditions) {
    std::vector<int> comps;
    for (int k = 0; k < dim; ++k)
      if (c.mask.on[static_cast<std::size_t>(k)]) comps.push_back(k);
    for (const Index node : mesh.boundary_nodes(c.boundary))
      for (const int k : comps)
        if (multiplier_of.emplace(std::pair{node, k}, n_mult).second) ++n_mult;
  }
  q.assign(static_cast<std::size_t>(n_mult), 0.0);
  for (const auto& c : conditions) {
    std::vector<int> comps;
    for (int k = 0; k < dim; ++k)
      if (c.mask.on[static_cast<std::size_t>(k)]) comps.push_back(k);
    FacetGauss<dim> scheme(mesh, c.boundary, options.quadrature_degree);
    for (Index f = 0; f < scheme.n_cells(); ++f) {
      scheme.reinit(f, approx, pv);
      const BoundaryFacet& facet = scheme.facets()[static_cast<std::size_t>(f)];
      const auto cell = mesh.cell_nodes(facet.cell);
      const auto local = face_nodes(mesh.cell_type, facet.face);
      for (int qp = 0; qp < pv.n_points(); ++qp) {
        const auto& p = pv.point(qp);
        double psi[max_nodes_per_face], dpsi[max_nodes_per_face * 2];
        reference_shape(ft, p.face_s.data(), psi, dpsi);
        const double w = p.JxW * measure_factor(model, p.x[0]);
        const Vec<dim> g = c.value(p.x);
        for (int m = 0; m < n_face_nodes; ++m) {
          const Index node = cell[static_cast<std::size_t>(local[static_cast<std::size_t>(m)])];
          for (const int k : comps) {
            const Index row = multiplier_of.at({node, k});
            q[static_cast<std::size_t>(row)] += w * psi[m] * g[k];
            for (int b = 0; b < pv.n_shapes(); ++b) {
              const double v = w * psi[m] * pv.shape(b, qp);
              if (v != 0.0) g_triplets.emplace_back(n_field + row, dofs.dof(pv.basis_ids()[static_cast<std::size_t>(b)], k), v);
            }
          }
        }
      }
    }
  }
  // [K Gᵀ; G 0]: copy K's entries and G's (both orientations) into one matrix.
  std::vector<Eigen::Triplet<double, Index>> all;
  all.reserve(static_cast<std::size_t>(sys.K.nonZeros()) + 2 * g_triplets.size());
  for (Index j = 0; j < sys.K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(sys.K, j); it; ++it) all.emplace_back(it.row(), j, it.value());
  for (const auto& t : g_triplets) {
    all.push_back(t);
    all.emplace_back(t.col(), t.row(), t.value());
  }
  SparseMatrix A(n_field + n_mult, n_field + n_mult);
  A.setFromTriplets(all.begin(), all.end());
  sys.K = std::move(A);
  Vector f(n_field + n_mult);
  f.head(n_field) = sys.f;
  f.tail(n_mult) = Eigen::Map<const Vector>(q.data(), n_mult);
  sys.f = std::move(f);
  sys.positive_definite = false;
}

}  // namespace

template <int dim>
std::vector<FacetGauss<dim>> essential_bc_schemes(const std::vector<DirichletCondition<dim>>& conditions,
                                                  const BcOptions& options, const Mesh<dim>& boundary_mesh) {
  std::vector<FacetGauss<dim>> schemes;
  if (options.method == BcMethod::Penalty || options.method == BcMethod::Nitsche || options.method == BcMethod::Lagrange)
    for (const auto& c : conditions) schemes.emplace_back(boundary_mesh, c.boundary, options.quadrature_degree);
  return schemes;
}

template <int dim>
void impose_essential_bcs(const std::vector<DirichletCondition<dim>>& conditions, const BcOptions& options,
                          ElasticModel model, const IsotropicElastic& material, const Mesh<dim>& boundary_mesh,
                          const Assembler<dim>& assembler, LinearSystem& system) {
  system.n_field_dofs = assembler.dofs().n_field_dofs();
  switch (options.method) {
    case BcMethod::Direct: impose_direct(conditions, boundary_mesh, assembler, system); return;
    case BcMethod::Lagrange: impose_lagrange(conditions, options, model, boundary_mesh, assembler, system); return;
    case BcMethod::Penalty:
    case BcMethod::Nitsche: {
      for (const auto& c : conditions) {
        FacetGauss<dim> scheme(boundary_mesh, c.boundary, options.quadrature_degree);
        if (options.method == BcMethod::Penalty) {
          PenaltyTerm<dim> term(model, options.penalty_factor * material.youngs_modulus, c.mask, c.value);
          assembler.add(scheme, term, &system.K, &system.f);
        } else {
          NitscheTerm<dim> term(model, material, options.nitsche_factor, c.mask, c.value);
          assembler.add(scheme, term, &system.K, &system.f);
        }
      }
      return;
    }
  }
}

template std::vector<FacetGauss<2>> essential_bc_schemes<2>(const std::vector<DirichletCondition<2>>&, const BcOptions&, const Mesh<2>&);
template std::vector<FacetGauss<3>> essential_bc_schemes<3>(const std::vector<DirichletCondition<3>>&, const BcOptions&, const Mesh<3>&);
template void impose_essential_bcs<2>(const std::vector<DirichletCondition<2>>&, const BcOptions&, ElasticModel,
                                      const IsotropicElastic&, const Mesh<2>&, const Assembler<2>&, LinearSystem&);
template void impose_essential_bcs<3>(const std::vector<DirichletCondition<3>>&, const BcOptions&, ElasticModel,
                                      const IsotropicElastic&, const Mesh<3>&, const Assembler<3>&, LinearSystem&);

}  // namespace xefg
