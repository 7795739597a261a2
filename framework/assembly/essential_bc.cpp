#include "framework/assembly/essential_bc.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "framework/core/enum_names.hpp"
#include "framework/core/error.hpp"
#include "framework/mesh/reference_element.hpp"

namespace xefg {

namespace {
constexpr std::array<EnumName<BcMethod>, 5> bc_method_table{{{BcMethod::Direct, "direct"},
                                                             {BcMethod::Penalty, "penalty"},
                                                             {BcMethod::Nitsche, "nitsche"},
                                                             {BcMethod::Lagrange, "lagrange"},
                                                             {BcMethod::Transformation, "transformation"}}};
}  // namespace

BcMethod parse_bc_method(const std::string& name) {
  return parse_enum(bc_method_table, name, "essential-BC method");
}

std::string to_string(BcMethod method) {
  return enum_name(bc_method_table, method);
}

namespace {

// Fixed dofs and their values from nodal conditions (basis index = mesh node index); owner is
// the first condition that fixes each dof (for its reaction).
template <int dim>
void collect_nodal_constraints(const std::vector<DirichletCondition<dim>>& conditions, const Mesh<dim>& mesh,
                               const DofMap& dofs, std::vector<char>& fixed, std::vector<double>& value,
                               std::vector<int>& owner) {
  owner.assign(fixed.size(), -1);
  for (std::size_t c = 0; c < conditions.size(); ++c)
    for (const Index node : mesh.boundary_nodes(conditions[c].boundary)) {
      const Vec<dim> g = conditions[c].value(mesh.nodes[static_cast<std::size_t>(node)]);
      for (int k = 0; k < dim; ++k)
        if (conditions[c].mask.on[static_cast<std::size_t>(k)]) {
          const auto d = static_cast<std::size_t>(dofs.dof(node, k));
          fixed[d] = 1;
          value[d] = g[k];
          if (owner[d] < 0) owner[d] = static_cast<int>(c);
        }
    }
}

// Keeps the columns and loads of the fixed dofs before elimination (for the reactions).
void keep_constrained_columns(const std::vector<char>& fixed, const std::vector<int>& owner, int n_components,
                              LinearSystem& sys) {
  ReactionData& r = sys.reactions;
  std::vector<Eigen::Triplet<double, Index>> t;
  std::vector<double> loads;
  r.owner.clear();
  r.component.clear();
  Index n_c = 0;
  for (Index j = 0; j < sys.K.outerSize(); ++j) {
    if (!fixed[static_cast<std::size_t>(j)]) continue;
    for (SparseMatrix::InnerIterator it(sys.K, j); it; ++it) t.emplace_back(it.row(), n_c, it.value());
    loads.push_back(sys.f[j]);
    r.owner.push_back(owner[static_cast<std::size_t>(j)]);
    r.component.push_back(static_cast<int>(j % n_components));
    ++n_c;
  }
  r.constrained_columns.resize(sys.K.rows(), n_c);
  r.constrained_columns.setFromTriplets(t.begin(), t.end());
  r.constrained_loads = Eigen::Map<const Vector>(loads.data(), n_c);
}

// Symmetric elimination: f −= K(:, c) g_c, rows and columns of fixed dofs zeroed, K_dd = s,
// f_d = s g_d with s the mean |diagonal| (keeps K SPD and well scaled).
void eliminate(const std::vector<char>& fixed, const std::vector<double>& value, LinearSystem& sys) {
  double scale = 0.0;
  for (Index j = 0; j < sys.K.rows(); ++j) scale += std::abs(sys.K.coeff(j, j));
  scale /= static_cast<double>(std::max<Index>(1, sys.K.rows()));
  const Vector g = Eigen::Map<const Vector>(value.data(), static_cast<Index>(value.size()));
  sys.f -= sys.K * g;
  for (Index j = 0; j < sys.K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(sys.K, j); it; ++it)
      if (fixed[static_cast<std::size_t>(it.row())] || fixed[static_cast<std::size_t>(j)])
        it.valueRef() = (it.row() == j) ? scale : 0.0;
  for (std::size_t d = 0; d < fixed.size(); ++d)
    if (fixed[d]) sys.f[static_cast<Index>(d)] = scale * value[d];
}

template <int dim>
void impose_direct(const std::vector<DirichletCondition<dim>>& conditions, const Mesh<dim>& mesh,
                   const Assembler<dim>& assembler, LinearSystem& sys) {
  const Approximation<dim>& approx = assembler.approximation();
  if (!approx.is_interpolating())
    throw InputError("essential BC method 'direct' needs an interpolating basis, but '" + approx.name() +
                     "' is not; use lagrange, penalty, nitsche or transformation");
  if (approx.n_basis() != mesh.n_nodes())
    throw InputError("essential BC method 'direct': the boundary mesh is not the approximation's mesh");
  std::vector<double> value(static_cast<std::size_t>(sys.K.rows()), 0.0);
  std::vector<char> fixed(static_cast<std::size_t>(sys.K.rows()), 0);
  std::vector<int> owner;
  collect_nodal_constraints(conditions, mesh, assembler.dofs(), fixed, value, owner);
  keep_constrained_columns(fixed, owner, assembler.dofs().n_components(), sys);
  eliminate(fixed, value, sys);
}

// Boundary transformation (LS-DYNA's IEBT = 1 restricted to the constrained nodes B; Chen &
// Wang 2000): the unknowns of the nodes in B become nodal values û_J = u(x_J) =
// Σ_I φ_I(x_J) u_I, i.e. u_B = Λ_BB⁻¹ (û_B − Λ_BO u_O). With u = T v, the system becomes
// Tᵀ K T v = Tᵀ f and the conditions are imposed directly on û_J. Afterwards u = T v.
template <int dim>
void impose_transformation(const std::vector<DirichletCondition<dim>>& conditions, const Mesh<dim>& mesh,
                           const Assembler<dim>& assembler, LinearSystem& sys) {
  const Approximation<dim>& approx = assembler.approximation();
  const DofMap& dofs = assembler.dofs();
  if (approx.n_basis() != mesh.n_nodes())
    throw InputError("essential BC method 'transformation' needs the approximation's nodes to be the mesh nodes");
  std::vector<Index> B;
  for (const auto& c : conditions) {
    const auto nodes = mesh.boundary_nodes(c.boundary);
    B.insert(B.end(), nodes.begin(), nodes.end());
  }
  std::sort(B.begin(), B.end());
  B.erase(std::unique(B.begin(), B.end()), B.end());
  const auto nb = static_cast<Index>(B.size());
  std::vector<Index> pos(static_cast<std::size_t>(approx.n_basis()), -1);
  for (Index j = 0; j < nb; ++j) pos[static_cast<std::size_t>(B[static_cast<std::size_t>(j)])] = j;
  Matrix lbb = Matrix::Zero(nb, nb);
  std::vector<std::pair<Index, std::pair<Index, double>>> lbo;  // (j, (K ∉ B, φ_K(x_J)))
  ShapeSet<dim> s;
  for (Index j = 0; j < nb; ++j) {
    approx.evaluate(mesh.nodes[static_cast<std::size_t>(B[static_cast<std::size_t>(j)])], {}, s);
    for (std::size_t k = 0; k < s.ids.size(); ++k) {
      const Index p = pos[static_cast<std::size_t>(s.ids[k])];
      if (p >= 0) {
        lbb(j, p) = s.values[k];
      } else {
        lbo.push_back({j, {s.ids[k], s.values[k]}});
      }
    }
  }
  const Eigen::FullPivLU<Matrix> lu(lbb);
  if (lu.rank() < nb || lu.rcond() < 1e-12)
    throw NumericalError(
        "essential BC method 'transformation': the boundary nodes' shape-function matrix is singular "
        "(rcond " +
        std::to_string(lu.rcond()) + "); increase the dilation or use lagrange/nitsche");
  const Matrix M = lu.inverse();
  // C = −M Λ_BO, column per distinct outside node.
  std::map<Index, Vector> c_cols;
  for (const auto& [j, kv] : lbo) {
    auto [it, inserted] = c_cols.try_emplace(kv.first, Vector::Zero(nb));
    it->second -= M.col(j) * kv.second;
  }
  std::vector<Eigen::Triplet<double, Index>> t;
  const int nc = dofs.n_components();
  for (Index I = 0; I < approx.n_basis(); ++I)
    if (pos[static_cast<std::size_t>(I)] < 0)
      for (int k = 0; k < nc; ++k) t.emplace_back(dofs.dof(I, k), dofs.dof(I, k), 1.0);
  for (Index i = 0; i < nb; ++i)
    for (int k = 0; k < nc; ++k) {
      const Index row = dofs.dof(B[static_cast<std::size_t>(i)], k);
      for (Index j = 0; j < nb; ++j)
        if (M(i, j) != 0.0) t.emplace_back(row, dofs.dof(B[static_cast<std::size_t>(j)], k), M(i, j));
      for (const auto& [K, col] : c_cols)
        if (col[i] != 0.0) t.emplace_back(row, dofs.dof(K, k), col[i]);
    }
  SparseMatrix T(sys.K.rows(), sys.K.cols());
  T.setFromTriplets(t.begin(), t.end());
  SparseMatrix Kt = SparseMatrix(T.transpose()) * sys.K * T;
  sys.K = std::move(Kt);
  sys.f = T.transpose() * sys.f;
  sys.transform = std::move(T);
  std::vector<double> value(static_cast<std::size_t>(sys.K.rows()), 0.0);
  std::vector<char> fixed(static_cast<std::size_t>(sys.K.rows()), 0);
  std::vector<int> owner;
  collect_nodal_constraints(conditions, mesh, dofs, fixed, value, owner);
  keep_constrained_columns(fixed, owner, dofs.n_components(), sys);
  eliminate(fixed, value, sys);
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
  PointValues<dim> pv;
  const CellType ft = face_type(mesh.cell_type);
  const int n_face_nodes = cell_info(ft).n_nodes;
  // One multiplier per (boundary node, constrained component), shared by all conditions
  // that constrain it: a corner on two fixed edges gets one row (the sum of both edges'
  // integrals), so G keeps full row rank.
  std::map<std::pair<Index, int>, Index> multiplier_of;
  std::vector<int> multiplier_component;
  for (const auto& c : conditions) {
    std::vector<int> comps;
    for (int k = 0; k < dim; ++k)
      if (c.mask.on[static_cast<std::size_t>(k)]) comps.push_back(k);
    for (const Index node : mesh.boundary_nodes(c.boundary))
      for (const int k : comps)
        if (multiplier_of.emplace(std::pair{node, k}, n_mult).second) {
          multiplier_component.push_back(k);
          ++n_mult;
        }
  }
  q.assign(static_cast<std::size_t>(n_mult), 0.0);
  auto& weights = sys.reactions.multiplier_weights;
  weights.assign(conditions.size() * dim, {});
  for (std::size_t ci = 0; ci < conditions.size(); ++ci) {
    const auto& c = conditions[ci];
    std::map<Index, double> weight_of;  // multiplier row → ∫_Γc ψ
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
            weight_of[row] += w * psi[m];
            for (int b = 0; b < pv.n_shapes(); ++b) {
              const double v = w * psi[m] * pv.shape(b, qp);
              if (v != 0.0)
                g_triplets.emplace_back(n_field + row, dofs.dof(pv.basis_ids()[static_cast<std::size_t>(b)], k), v);
            }
          }
        }
      }
    }
    for (const auto& [row, weight] : weight_of) {
      const auto k = static_cast<std::size_t>(multiplier_component[static_cast<std::size_t>(row)]);
      weights[ci * dim + k].emplace_back(row, weight);
    }
  }
  // [K Gᵀ; G 0] built column by column (CSC, rows sorted): column j < n holds K's column j,
  // then G's column j shifted below K; column n + r holds row r of G. One O(nnz) copy; the
  // rows stay sorted because K's are (make_matrix and Eigen's sparse products sort them).
  SparseMatrix G(n_mult, n_field);
  for (auto& t : g_triplets) t = Eigen::Triplet<double, Index>(t.row() - n_field, t.col(), t.value());
  G.setFromTriplets(g_triplets.begin(), g_triplets.end());
  const SparseMatrix Gt = G.transpose();
  sys.K.makeCompressed();
  const Index n_all = n_field + n_mult;
  SparseMatrix A(n_all, n_all);
  A.resizeNonZeros(sys.K.nonZeros() + 2 * G.nonZeros());
  Index* outer = A.outerIndexPtr();
  Index* inner = A.innerIndexPtr();
  double* value = A.valuePtr();
  Index pos = 0;
  auto append = [&](const SparseMatrix& M, Index col, Index row_shift) {
    for (SparseMatrix::InnerIterator it(M, col); it; ++it, ++pos) {
      inner[pos] = it.row() + row_shift;
      value[pos] = it.value();
    }
  };
  for (Index j = 0; j < n_field; ++j) {
    outer[j] = pos;
    append(sys.K, j, 0);
    append(G, j, n_field);
  }
  for (Index r = 0; r < n_mult; ++r) {
    outer[n_field + r] = pos;
    append(Gt, r, 0);
  }
  outer[n_all] = pos;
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
  if (options.method == BcMethod::Penalty || options.method == BcMethod::Nitsche ||
      options.method == BcMethod::Lagrange)
    for (const auto& c : conditions) schemes.emplace_back(boundary_mesh, c.boundary, options.quadrature_degree);
  return schemes;
}

template <int dim>
void impose_essential_bcs(const std::vector<DirichletCondition<dim>>& conditions, const BcOptions& options,
                          ElasticModel model, const MaterialMap& material, const Mesh<dim>& boundary_mesh,
                          const Assembler<dim>& assembler, LinearSystem& system) {
  system.n_field_dofs = assembler.dofs().n_field_dofs();
  switch (options.method) {
    case BcMethod::Direct:
      impose_direct(conditions, boundary_mesh, assembler, system);
      return;
    case BcMethod::Transformation:
      impose_transformation(conditions, boundary_mesh, assembler, system);
      return;
    case BcMethod::Lagrange:
      impose_lagrange(conditions, options, model, boundary_mesh, assembler, system);
      return;
    case BcMethod::Penalty:
    case BcMethod::Nitsche: {
      // Each facet's term takes the material of the cell it bounds.
      for (const auto& c : conditions) {
        FacetGauss<dim> scheme(boundary_mesh, c.boundary, options.quadrature_degree);
        for_each_material_part<dim>(
            scheme, material, [&](const QuadratureScheme<dim>& part, const IsotropicElastic& m) {
              if (options.method == BcMethod::Penalty) {
                PenaltyTerm<dim> term(model, options.penalty_factor * m.youngs_modulus, c.mask, c.value);
                assembler.add(part, term, &system.K, &system.f);
              } else {
                NitscheTerm<dim> term(model, m, options.nitsche_factor, c.mask, c.value);
                assembler.add(part, term, &system.K, &system.f);
              }
            });
      }
      return;
    }
  }
}

namespace {

// Σ_I (f_c − K_c u)_I per component of one weak term over its boundary scheme: the force the
// term exerts on the body (the integrand itself is the oracle of its own reaction).
template <int dim>
Vec<dim> term_resultant(const QuadratureScheme<dim>& scheme, const Integrand<dim>& term,
                        const Approximation<dim>& approx, const DofMap& dofs, const Vector& u) {
  Vec<dim> r = Vec<dim>::Zero();
  PointValues<dim> pv;
  Matrix ke;
  Vector fe, ue;
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.reinit(c, approx, pv);
    const int n = pv.n_shapes() * dim;
    ke.setZero(n, n);
    fe.setZero(n);
    ue.resize(n);
    for (int a = 0; a < pv.n_shapes(); ++a)
      for (int k = 0; k < dim; ++k) ue[a * dim + k] = u[dofs.dof(pv.basis_ids()[static_cast<std::size_t>(a)], k)];
    term.add_cell_matrix(pv, ke);
    term.add_cell_vector(pv, fe);
    const Vector re = fe - ke * ue;
    for (int a = 0; a < pv.n_shapes(); ++a) r += re.template segment<dim>(a * dim);
  }
  return r;
}

}  // namespace

template <int dim>
std::vector<Vec<dim>> essential_bc_reactions(const std::vector<DirichletCondition<dim>>& conditions,
                                             const BcOptions& options, ElasticModel model, const MaterialMap& material,
                                             const Mesh<dim>& boundary_mesh, const Assembler<dim>& assembler,
                                             const LinearSystem& system, const Vector& solution, const Vector& u) {
  std::vector<Vec<dim>> out(conditions.size(), Vec<dim>::Zero());
  const ReactionData& r = system.reactions;
  switch (options.method) {
    case BcMethod::Direct:
    case BcMethod::Transformation: {
      const Vector x = solution.head(r.constrained_columns.rows());
      const Vector residual = r.constrained_columns.transpose() * x - r.constrained_loads;
      for (Index i = 0; i < residual.size(); ++i)
        out[static_cast<std::size_t>(r.owner[static_cast<std::size_t>(i)])][r.component[static_cast<std::size_t>(i)]] +=
            residual[i];
      return out;
    }
    case BcMethod::Lagrange: {
      const Index n_field = system.n_field_dofs;
      for (std::size_t c = 0; c < conditions.size(); ++c)
        for (int k = 0; k < dim; ++k)
          for (const auto& [row, weight] : r.multiplier_weights[c * dim + static_cast<std::size_t>(k)])
            out[c][k] -= weight * solution[n_field + row];
      return out;
    }
    case BcMethod::Penalty:
    case BcMethod::Nitsche:
      for (std::size_t c = 0; c < conditions.size(); ++c) {
        const DirichletCondition<dim>& dc = conditions[c];
        FacetGauss<dim> scheme(boundary_mesh, dc.boundary, options.quadrature_degree);
        for_each_material_part<dim>(
            scheme, material, [&](const QuadratureScheme<dim>& part, const IsotropicElastic& m) {
              if (options.method == BcMethod::Penalty) {
                const PenaltyTerm<dim> term(model, options.penalty_factor * m.youngs_modulus, dc.mask, dc.value);
                out[c] += term_resultant(part, term, assembler.approximation(), assembler.dofs(), u);
              } else {
                const NitscheTerm<dim> term(model, m, options.nitsche_factor, dc.mask, dc.value);
                out[c] += term_resultant(part, term, assembler.approximation(), assembler.dofs(), u);
              }
            });
      }
      return out;
  }
  return out;
}

template std::vector<Vec<2>> essential_bc_reactions<2>(const std::vector<DirichletCondition<2>>&, const BcOptions&,
                                                       ElasticModel, const MaterialMap&, const Mesh<2>&,
                                                       const Assembler<2>&, const LinearSystem&, const Vector&,
                                                       const Vector&);
template std::vector<Vec<3>> essential_bc_reactions<3>(const std::vector<DirichletCondition<3>>&, const BcOptions&,
                                                       ElasticModel, const MaterialMap&, const Mesh<3>&,
                                                       const Assembler<3>&, const LinearSystem&, const Vector&,
                                                       const Vector&);
template std::vector<FacetGauss<2>> essential_bc_schemes<2>(const std::vector<DirichletCondition<2>>&, const BcOptions&,
                                                            const Mesh<2>&);
template std::vector<FacetGauss<3>> essential_bc_schemes<3>(const std::vector<DirichletCondition<3>>&, const BcOptions&,
                                                            const Mesh<3>&);
template void impose_essential_bcs<2>(const std::vector<DirichletCondition<2>>&, const BcOptions&, ElasticModel,
                                      const MaterialMap&, const Mesh<2>&, const Assembler<2>&, LinearSystem&);
template void impose_essential_bcs<3>(const std::vector<DirichletCondition<3>>&, const BcOptions&, ElasticModel,
                                      const MaterialMap&, const Mesh<3>&, const Assembler<3>&, LinearSystem&);

}  // namespace xefg
