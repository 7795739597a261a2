// Direct and transformation imposition: both fix nodal values by symmetric elimination.
//   direct          the basis is interpolating (Lagrange FE): u_J = g(x_J) on the constrained
//                   nodes; the rows stay as K_dd = s, f_d = s g (s = mean |diag|), keeping SPD.
//   transformation  (meshfree; Chen & Wang 2000, LS-DYNA's IEBT) the unknowns of the
//                   constrained nodes B become nodal values û_J = Σ_I φ_I(x_J) u_I, so
//                   u_B = Λ_BB⁻¹ (û_B − Λ_BO u_O); with u = T v the system is Tᵀ K T v = Tᵀ f
//                   and û_B = g(x_B) is imposed directly; afterwards u = T v.
// The transformation of B only and LS-DYNA's full transformation (every unknown a nodal value)
// give the same solution: both seek u with Σ_I φ_I(x_J) u_I = g(x_J) at the nodes J ∈ B and
// test with the v that vanish there, i.e. they are collocation multipliers at the boundary
// nodes; the partial one keeps T sparse. Neither passes the linear patch test exactly with a
// non-interpolating basis: the test functions do not vanish on Γ_u between the nodes, so the
// equations miss ∫_Γu v·σn (tests/unit/test_efg_bc_patch.cpp bounds it and checks the
// collocation equivalence). Where Γu carries a large traction the miss does not vanish with h:
// on the Kirsch plate's symmetry lines (σ_xx = 3σ at the hole) EFG linear stays at 0.5–0.9 %
// energy error under uniform refinement, while Nitsche converges (0.33 → 0.16 %, measured).
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "framework/assembly/bc_methods.hpp"
#include "framework/core/error.hpp"

namespace xefg {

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
// f_d = s g_d with s the mean |diagonal| (keeps K SPD and well scaled). f_d is set where K holds
// the diagonal entry (every fixed dof of a solvable system): a distributed run's part (a rank's
// cells only) then eliminates consistently, the parts' sum being Σ s_r on the diagonal and
// Σ s_r g_d on the right, so u_d = g_d again.
void eliminate(const std::vector<char>& fixed, const std::vector<double>& value, LinearSystem& sys) {
  double scale = 0.0;
  for (Index j = 0; j < sys.K.rows(); ++j) scale += std::abs(sys.K.coeff(j, j));
  scale /= static_cast<double>(std::max<Index>(1, sys.K.rows()));
  const Vector g = Eigen::Map<const Vector>(value.data(), static_cast<Index>(value.size()));
  sys.f -= sys.K * g;
  for (Index j = 0; j < sys.K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(sys.K, j); it; ++it)
      if (fixed[static_cast<std::size_t>(it.row())] || fixed[static_cast<std::size_t>(j)]) {
        it.valueRef() = (it.row() == j) ? scale : 0.0;
        if (it.row() == j) sys.f[j] = scale * value[static_cast<std::size_t>(j)];
      }
  for (std::size_t d = 0; d < fixed.size(); ++d)
    if (fixed[d] && sys.K.col(static_cast<Index>(d)).nonZeros() == 0) sys.f[static_cast<Index>(d)] = 0.0;
}

// reaction = K_cᵀ x − f_c at the constrained dofs, summed per owning condition and component.
template <int dim>
std::vector<Vec<dim>> nodal_reactions(std::size_t n_conditions, const LinearSystem& system, const Vector& solution) {
  std::vector<Vec<dim>> out(n_conditions, Vec<dim>::Zero());
  const ReactionData& r = system.reactions;
  const Vector x = solution.head(r.constrained_columns.rows());
  const Vector residual = r.constrained_columns.transpose() * x - r.constrained_loads;
  for (Index i = 0; i < residual.size(); ++i)
    out[static_cast<std::size_t>(r.owner[static_cast<std::size_t>(i)])][r.component[static_cast<std::size_t>(i)]] +=
        residual[i];
  return out;
}

// Fixes the nodal values of the conditions' nodes in `sys` (after any transformation).
template <int dim>
void fix_nodal_values(const std::vector<DirichletCondition<dim>>& conditions, const Mesh<dim>& mesh, const DofMap& dofs,
                      LinearSystem& sys) {
  std::vector<double> value(static_cast<std::size_t>(sys.K.rows()), 0.0);
  std::vector<char> fixed(static_cast<std::size_t>(sys.K.rows()), 0);
  std::vector<int> owner;
  collect_nodal_constraints(conditions, mesh, dofs, fixed, value, owner);
  keep_constrained_columns(fixed, owner, dofs.n_components(), sys);
  eliminate(fixed, value, sys);
}

template <int dim>
class DirectBc final : public EssentialBcMethod<dim> {
 public:
  [[nodiscard]] std::string name() const override { return "direct"; }
  void impose(const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& ctx,
              LinearSystem& sys) const override {
    const Approximation<dim>& approx = ctx.assembler.approximation();
    if (!approx.is_interpolating())
      throw InputError("essential BC method 'direct' needs an interpolating basis, but '" + approx.name() +
                       "' is not; use lagrange, penalty, nitsche or transformation");
    // The nodal functions carry the nodal values; enrichments vanish at the nodes and stay free.
    if (approx.n_nodal_basis() != ctx.boundary_mesh.n_nodes())
      throw InputError("essential BC method 'direct': the boundary mesh is not the approximation's mesh");
    fix_nodal_values(conditions, ctx.boundary_mesh, ctx.assembler.dofs(), sys);
  }
  [[nodiscard]] std::vector<Vec<dim>> reactions(const std::vector<DirichletCondition<dim>>& conditions,
                                                const BcContext<dim>&, const LinearSystem& system,
                                                const Vector& solution, const Vector&) const override {
    return nodal_reactions<dim>(conditions.size(), system, solution);
  }
};

template <int dim>
class TransformationBc final : public EssentialBcMethod<dim> {
 public:
  [[nodiscard]] std::string name() const override { return "transformation"; }
  void impose(const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& ctx,
              LinearSystem& sys) const override;
  [[nodiscard]] std::vector<Vec<dim>> reactions(const std::vector<DirichletCondition<dim>>& conditions,
                                                const BcContext<dim>&, const LinearSystem& system,
                                                const Vector& solution, const Vector&) const override {
    return nodal_reactions<dim>(conditions.size(), system, solution);
  }

 private:
  /// T and E depend on the approximation and the constrained nodes only, not on the values or
  /// on K: kept from the last call (a Newton loop imposes the same conditions every iteration;
  /// rebuilding them took 2/3 of the imposition on an EFG upsetting run).
  struct Transform {
    const Approximation<dim>* approximation = nullptr;
    Index n_basis = -1, n_rows = -1;
    std::vector<Index> nodes;
    SparseMatrix T, E;
  };
  Transform build_transform(const std::vector<Index>& B, const BcContext<dim>& ctx, Index n_rows) const;
  mutable std::mutex mutex_;
  mutable Transform cache_;
};

template <int dim>
void TransformationBc<dim>::impose(const std::vector<DirichletCondition<dim>>& conditions, const BcContext<dim>& ctx,
                                   LinearSystem& sys) const {
  const Mesh<dim>& mesh = ctx.boundary_mesh;
  const Approximation<dim>& approx = ctx.assembler.approximation();
  const DofMap& dofs = ctx.assembler.dofs();
  if (approx.n_nodal_basis() != mesh.n_nodes())
    throw InputError("essential BC method 'transformation' needs the approximation's nodes to be the mesh nodes");
  std::vector<Index> B;
  for (const auto& c : conditions) {
    const auto nodes = mesh.boundary_nodes(c.boundary);
    B.insert(B.end(), nodes.begin(), nodes.end());
  }
  std::sort(B.begin(), B.end());
  B.erase(std::unique(B.begin(), B.end()), B.end());
  const std::lock_guard<std::mutex> lock(mutex_);
  if (cache_.approximation != &approx || cache_.n_basis != approx.n_basis() || cache_.n_rows != sys.K.rows() ||
      cache_.nodes != B)
    cache_ = build_transform(B, ctx, sys.K.rows());
  const SparseMatrix& E = cache_.E;
  // Tᵀ K T = K + K E + (K E)ᵀ + Eᵀ (K E) (K is the symmetric stiffness here: no multipliers
  // yet). The products with E's few rows cost O(|B| · column length · row length of E), not two
  // full sparse products of K (those took 20 % of an EFG run, measured on the L-shape at 9.7k
  // dofs).
  const SparseMatrix KE = sys.K * E;
  const SparseMatrix KEt = KE.transpose();
  const SparseMatrix EtKE = SparseMatrix(E.transpose()) * KE;
  sys.K = SparseMatrix(sys.K + KE + KEt + EtKE);
  sys.f += E.transpose() * sys.f;
  sys.transform = cache_.T;
  fix_nodal_values(conditions, mesh, dofs, sys);
}

template <int dim>
typename TransformationBc<dim>::Transform TransformationBc<dim>::build_transform(const std::vector<Index>& B,
                                                                                 const BcContext<dim>& ctx,
                                                                                 Index n_rows) const {
  const Mesh<dim>& mesh = ctx.boundary_mesh;
  const Approximation<dim>& approx = ctx.assembler.approximation();
  const DofMap& dofs = ctx.assembler.dofs();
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
  // T = I off B; the rows of B hold M and C. E = T − I is nonzero in the rows of B only.
  std::vector<Eigen::Triplet<double, Index>> rows_of_b;
  const int nc = dofs.n_components();
  for (Index i = 0; i < nb; ++i)
    for (int k = 0; k < nc; ++k) {
      const Index row = dofs.dof(B[static_cast<std::size_t>(i)], k);
      for (Index j = 0; j < nb; ++j)
        if (M(i, j) != 0.0) rows_of_b.emplace_back(row, dofs.dof(B[static_cast<std::size_t>(j)], k), M(i, j));
      for (const auto& [K, col] : c_cols)
        if (col[i] != 0.0) rows_of_b.emplace_back(row, dofs.dof(K, k), col[i]);
    }
  std::vector<Eigen::Triplet<double, Index>> t = rows_of_b;
  for (Index I = 0; I < approx.n_basis(); ++I)
    for (int k = 0; k < nc; ++k)
      (pos[static_cast<std::size_t>(I)] < 0 ? t : rows_of_b)
          .emplace_back(dofs.dof(I, k), dofs.dof(I, k), pos[static_cast<std::size_t>(I)] < 0 ? 1.0 : -1.0);
  Transform out;
  out.approximation = &approx;
  out.n_basis = approx.n_basis();
  out.n_rows = n_rows;
  out.nodes = B;
  out.T.resize(n_rows, n_rows);
  out.E.resize(n_rows, n_rows);
  out.T.setFromTriplets(t.begin(), t.end());
  out.E.setFromTriplets(rows_of_b.begin(), rows_of_b.end());  // duplicates (B's diagonal) are summed
  return out;
}

}  // namespace

template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_direct_bc(const BcOptions&) {
  return std::make_unique<DirectBc<dim>>();
}
template <int dim>
std::unique_ptr<EssentialBcMethod<dim>> make_transformation_bc(const BcOptions&) {
  return std::make_unique<TransformationBc<dim>>();
}

template std::unique_ptr<EssentialBcMethod<2>> make_direct_bc<2>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<3>> make_direct_bc<3>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<2>> make_transformation_bc<2>(const BcOptions&);
template std::unique_ptr<EssentialBcMethod<3>> make_transformation_bc<3>(const BcOptions&);

}  // namespace xefg
