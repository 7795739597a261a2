#include "framework/solvers/linear_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <Eigen/CholmodSupport>
#include <Eigen/KLUSupport>
#include <Eigen/UmfPackSupport>

#include "framework/core/error.hpp"
#include "framework/core/memory_guard.hpp"
#include "framework/core/timer.hpp"

namespace xefg {
namespace {

std::string singular_hint() {
  return " Likely cause: rigid-body modes left free (no essential BC, or constraints on too few "
         "components), a basis function no integration point touches, or a zero material modulus.";
}

// Rows/cols with an all-zero column are unused dofs: name the first few.
void check_unused_dofs(const SparseMatrix& K) {
  std::string unused;
  int count = 0;
  for (Index j = 0; j < K.outerSize(); ++j) {
    double s = 0.0;
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) s += std::abs(it.value());
    if (s == 0.0) {
      if (count < 5) unused += (unused.empty() ? "" : ", ") + std::to_string(j);
      ++count;
    }
  }
  if (count > 0)
    throw NumericalError("singular system: " + std::to_string(count) + " dof(s) have an all-zero column (dofs " +
                         unused + (count > 5 ? ", ..." : "") + "); no integration point touches their basis function.");
}

}  // namespace

// Thin subclasses that expose the factor data Eigen keeps protected, for condition estimates.
// CholmodLLT is a member of SpdFactorisation::Impl, so it has this file's linkage by name
// (detail), not the anonymous namespace's.
namespace detail {
struct CholmodLLT : Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
  // A failed factorisation (not positive definite) becomes a NumericalError with a diagnostic
  // (or a caller's fallback to LU): CHOLMOD's own message on stderr would only add noise.
  CholmodLLT() { cholmod().print = 0; }
  double rcond() { return m_cholmodFactor ? cholmod_rcond(m_cholmodFactor, &cholmod()) : -1.0; }
  /// The symbolic analysis. A K made of dense b × b node blocks (b = 2, 3: a vector field on
  /// interleaved dofs) is ordered by AMD on its node graph, b² times fewer entries, the order
  /// expanded to the dofs and given to CHOLMOD (node_block_ordering; METIS too where CHOLMOD's
  /// own choice would try it); other matrices get CHOLMOD's own choice (AMD on the dofs, METIS
  /// where AMD's fill is poor). On the adaptive L-shape's EFG quadratic (2.7e6
  /// entries) the analysis takes about a third of the time, with the same fill.
  void analyze_pattern(const SparseMatrix& K) {
    const int b = node_block_size(K);
    if (b == 1) {
      analyzePattern(K);
      return;
    }
    std::vector<int> perm = node_block_ordering(K, b);
    if (m_cholmodFactor) cholmod_free_factor(&m_cholmodFactor, &cholmod());
    cholmod_sparse A = Eigen::viewAsCholmod(K.selfadjointView<Eigen::Lower>());
    const int nmethods = cholmod().nmethods, ordering = cholmod().method[0].ordering;
    cholmod().nmethods = 1;
    cholmod().method[0].ordering = CHOLMOD_GIVEN;
    m_cholmodFactor = cholmod_analyze_p(&A, perm.data(), nullptr, 0, &cholmod());
    cholmod().nmethods = nmethods;
    cholmod().method[0].ordering = ordering;
    if (!m_cholmodFactor)
      throw NumericalError("CHOLMOD: the symbolic analysis failed (status " + std::to_string(cholmod().status) +
                           ", out of memory or a bad ordering)");
    // CHOLMOD's own choice tries METIS as well when AMD's fill is poor (cholmod_analyze: flops
    // per factor entry ≥ 500 and factor entries ≥ 5 × those of A, large 3D meshes): the same test
    // here, and the smaller factor kept.
    const double lnz = cholmod().lnz, anz = 0.5 * static_cast<double>(K.nonZeros() + K.rows());
    if (cholmod().fl >= 500.0 * lnz && lnz >= 5.0 * anz) {
      cholmod_factor* own = cholmod_analyze(&A, &cholmod());
      if (own && cholmod().lnz < lnz) std::swap(own, m_cholmodFactor);
      if (own) cholmod_free_factor(&own, &cholmod());
    }
    m_isInitialized = true;
    m_info = Eigen::Success;
    m_analysisIsOk = true;
    m_factorizationIsOk = false;
  }

  /// b when every column's entries are whole b × b blocks on rows b·J … b·J + b − 1, the same
  /// rows in each of a node's b columns (sorted, compressed storage), else 1.
  static int node_block_size(const SparseMatrix& K) {
    if (!K.isCompressed() || K.rows() != K.cols()) return 1;
    const Index* outer = K.outerIndexPtr();
    const Index* inner = K.innerIndexPtr();
    for (const int b : {3, 2}) {
      if (K.rows() % b != 0) continue;
      bool blocked = true;
      for (Index j = 0; j < K.cols() && blocked; ++j) {
        const Index begin = outer[j], end = outer[j + 1], first = outer[j - j % b];
        blocked = (end - begin) % b == 0 && end - begin == outer[j - j % b + 1] - first;
        for (Index p = begin; p < end && blocked; p += b) {
          blocked = inner[p] % b == 0 && inner[first + (p - begin)] == inner[p];
          for (int k = 1; k < b && blocked; ++k) blocked = inner[p + k] == inner[p] + k;
        }
      }
      if (blocked) return b;
    }
    return 1;
  }

  /// AMD (cholmod_amd) on the node graph of a K of b × b blocks, expanded to the dofs: dof
  /// b·J + k of the order is b·P[J] + k.
  std::vector<int> node_block_ordering(const SparseMatrix& K, int b) {
    const Index nb = K.rows() / b;
    const Index* outer = K.outerIndexPtr();
    const Index* inner = K.innerIndexPtr();
    const auto nnz = static_cast<std::size_t>(K.nonZeros() / (b * b));
    cholmod_sparse* graph = cholmod_allocate_sparse(static_cast<std::size_t>(nb), static_cast<std::size_t>(nb), nnz, 1,
                                                    1, -1, CHOLMOD_PATTERN, &cholmod());
    if (!graph) throw NumericalError("CHOLMOD: no memory for the node graph of the ordering");
    auto* gp = static_cast<int*>(graph->p);
    auto* gi = static_cast<int*>(graph->i);
    gp[0] = 0;
    int pos = 0;
    for (Index J = 0; J < nb; ++J) {
      for (Index p = outer[J * b]; p < outer[J * b + 1]; p += b) gi[pos++] = inner[p] / b;
      gp[J + 1] = pos;
    }
    std::vector<int> block_perm(static_cast<std::size_t>(nb));
    const int ok = cholmod_amd(graph, nullptr, 0, block_perm.data(), &cholmod());
    cholmod_free_sparse(&graph, &cholmod());
    if (!ok) throw NumericalError("CHOLMOD: AMD failed on the node graph");
    std::vector<int> perm(static_cast<std::size_t>(K.rows()));
    for (Index J = 0; J < nb; ++J)
      for (int k = 0; k < b; ++k)
        perm[static_cast<std::size_t>(J * b + k)] = block_perm[static_cast<std::size_t>(J)] * b + k;
    return perm;
  }
};
}  // namespace detail
using detail::CholmodLLT;

namespace {

struct UmfpackLU : Eigen::UmfPackLU<SparseMatrix> {
  [[nodiscard]] double rcond() const { return m_umfpackInfo[UMFPACK_RCOND]; }
};
struct KluLU : Eigen::KLU<SparseMatrix> {
  double rcond() {
    if (!m_numeric || !m_symbolic) return -1.0;
    klu_rcond(m_symbolic, m_numeric, &m_common);
    return m_common.rcond;
  }
};

// One SuiteSparse direct solver: factorise (timed), diagnose a failure, estimate the
// condition, solve (timed). Factorisation is one of the Eigen wrappers above, kept across solves:
// while the pattern stays (a Newton loop) only the numeric factorisation is redone, on the same
// symbolic analysis (fill-reducing ordering, elimination tree, supernodes), which gives the
// numbers a fresh analysis and factorisation would, bit for bit (for CHOLMOD, analyze_pattern's:
// SpdFactorisation's compute() keeps Eigen's own analysis, AMD on the dofs).
template <class Factorisation>
void analyze(Factorisation& factor, const SparseMatrix& K) {
  if constexpr (std::is_same_v<Factorisation, CholmodLLT>)
    factor.analyze_pattern(K);
  else
    factor.analyzePattern(K);
}

template <class Factorisation>
class DirectSolver final : public LinearSolver {
 public:
  DirectSolver(std::string name, std::string failure, bool indefinite)
      : name_(std::move(name)), failure_(std::move(failure)), indefinite_(indefinite) {}
  Vector solve(const SparseMatrix& K, const Vector& f, SolveReport& report) override {
    check_unused_dofs(K);
    auto t0 = std::chrono::steady_clock::now();
    const std::uint64_t pattern = pattern_fingerprint(K);
    if (!analysed_ || pattern != pattern_) {
      analyze(factor_, K);
      pattern_ = pattern, analysed_ = true, report.pattern_setup = true;
    }
    factor_.factorize(K);
    report.factor_seconds = seconds_since(t0);
    if (factor_.info() != Eigen::Success) {
      analysed_ = false;
      throw NumericalError(failure_);
    }
    report.rcond_estimate = factor_.rcond();
    t0 = std::chrono::steady_clock::now();
    Vector u = factor_.solve(f);
    report.solve_seconds = seconds_since(t0);
    if (estimate_condition_) {
      double norm1 = 0.0;
      for (Index j = 0; j < K.outerSize(); ++j) norm1 = std::max(norm1, K.col(j).cwiseAbs().sum());
      report.condition_estimate =
          norm1 * inverse_one_norm_estimate(K.rows(), [this](const Vector& b) { return Vector(factor_.solve(b)); });
    }
    return u;
  }
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] bool factorises_indefinite() const override { return indefinite_; }

 private:
  std::string name_, failure_;
  bool indefinite_;
  Factorisation factor_;
  std::uint64_t pattern_ = 0;
  bool analysed_ = false;
};

std::unique_ptr<LinearSolver> make_cholmod() {
  return std::make_unique<DirectSolver<CholmodLLT>>(
      "cholmod",
      "CHOLMOD: the matrix is not positive definite (factorisation failed)." + singular_hint() +
          " For indefinite systems (Lagrange multipliers) use solver = \"umfpack\" or \"klu\".",
      false);
}
std::unique_ptr<LinearSolver> make_umfpack() {
  return std::make_unique<DirectSolver<UmfpackLU>>(
      "umfpack", "UMFPACK: the matrix is singular (LU failed)." + singular_hint(), true);
}
std::unique_ptr<LinearSolver> make_klu() {
  return std::make_unique<DirectSolver<KluLU>>("klu", "KLU: the matrix is singular (LU failed)." + singular_hint(),
                                               true);
}

}  // namespace

SolverMaker named_solver(std::string name) {
  return [name = std::move(name)](const MatrixTraits& traits) { return make_linear_solver(name, traits); };
}

std::uint64_t pattern_fingerprint(const SparseMatrix& K) {
  // FNV-1a over the size and, column by column, the count and row indices of the stored entries.
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 1099511628211ull; };
  mix(static_cast<std::uint64_t>(K.rows())), mix(static_cast<std::uint64_t>(K.cols()));
  for (Index j = 0; j < K.outerSize(); ++j) {
    std::uint64_t count = 0;
    for (SparseMatrix::InnerIterator it(K, j); it; ++it, ++count) mix(static_cast<std::uint64_t>(it.row()));
    mix(count);
  }
  return h;
}

std::unique_ptr<FixedSpdSolve> LinearSolver::prepare_fixed_spd(const SparseMatrix& S) const {
  return std::make_unique<SpdFactorisation>(S);
}

double inverse_one_norm_estimate(Index n, const std::function<Vector(const Vector&)>& solve) {
  if (n == 0) return 0.0;
  Vector x = Vector::Constant(n, 1.0 / static_cast<double>(n));
  double estimate = 0.0;
  Index last = -1;
  for (int it = 0; it < 5; ++it) {
    const Vector y = solve(x);
    estimate = std::max(estimate, y.lpNorm<1>());
    const Vector xi = y.unaryExpr([](double v) { return v >= 0.0 ? 1.0 : -1.0; });
    const Vector z = solve(xi);  // Kᵀ = K
    Index j = 0;
    const double zmax = z.cwiseAbs().maxCoeff(&j);
    if (zmax <= z.dot(x) || j == last) break;
    x.setZero();
    x[j] = 1.0;
    last = j;
  }
  Vector alt(n);
  for (Index i = 0; i < n; ++i)
    alt[i] =
        (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(std::max<Index>(1, n - 1)));
  return std::max(estimate, 2.0 * solve(alt).lpNorm<1>() / (3.0 * static_cast<double>(n)));
}

struct SpdFactorisation::Impl {
  CholmodLLT factor;
};

SpdFactorisation::SpdFactorisation(const SparseMatrix& K) : impl_(std::make_unique<Impl>()) {
  impl_->factor.compute(K);
  if (impl_->factor.info() != Eigen::Success)
    throw NumericalError("CHOLMOD: the matrix is not positive definite (factorisation failed)." + singular_hint());
}
SpdFactorisation::~SpdFactorisation() = default;
SpdFactorisation::SpdFactorisation(SpdFactorisation&&) noexcept = default;
SpdFactorisation& SpdFactorisation::operator=(SpdFactorisation&&) noexcept = default;

Vector SpdFactorisation::solve(const Vector& b) const {
  return impl_->factor.solve(b);
}

namespace {

/// A direct factor whose estimated fill is above the memory limit is refused before it is
/// attempted (the mesh's size guard takes the smaller of the direct and iterative estimates, so
/// a 3D mesh that only an iterative solve can hold passes it); callers without a size skip this.
void refuse_oversized_factor(const std::string& name, const MatrixTraits& traits) {
  if (traits.n_rows <= 0 || traits.dim <= 0) return;
  const std::string why =
      memory_refusal(direct_solve_bytes(static_cast<double>(traits.n_rows), traits.dim),
                     "solver '" + name + "': the sparse direct factor of " + std::to_string(traits.n_rows) + " dofs");
  if (why.empty()) return;
  throw InputError(why +
                   (iterative_solver_built() ? "; type = \"auto\" or \"petsc-cg-gamg\" solve it iteratively" : ""));
}

}  // namespace

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, const MatrixTraits& traits) {
  if (name == "cholmod" || name == "umfpack" || name == "klu" || name == "auto") refuse_oversized_factor(name, traits);
  if (name == "cholmod") {
    if (!traits.positive_definite || !traits.symmetric)
      throw InputError("solver 'cholmod' needs a symmetric positive definite system, but this one is " +
                       std::string(traits.symmetric ? "indefinite (Lagrange multipliers)" : "unsymmetric") +
                       "; use 'umfpack', 'klu' or 'auto'");
    return make_cholmod();
  }
  if (name == "umfpack") return make_umfpack();
  if (name == "klu") return make_klu();
  if (name == "auto") {
    if (traits.symmetric && traits.positive_definite) return make_cholmod();
    return make_umfpack();
  }
  throw InputError("unknown solver '" + name + "'; known: auto, cholmod, klu, umfpack");
}

void check_solution(const SparseMatrix& K, const Vector& f, const Vector& u, SolveReport& report) {
  if (!u.allFinite()) throw NumericalError(report.solver + ": the solution contains NaN or Inf." + singular_hint());
  const double fn = f.norm();
  report.relative_residual = (K * u - f).norm() / (fn > 0.0 ? fn : 1.0);
  if (report.rcond_estimate >= 0.0 && report.rcond_estimate < 1e-14)
    throw NumericalError(report.solver + ": the matrix is numerically singular (reciprocal condition estimate " +
                         std::to_string(report.rcond_estimate) + ")." + singular_hint());
  // An iterative solve stopped at rtol in the KSP's norm (for the `petsc` entry the preconditioned
  // one, which differs from the true residual's by up to the preconditioner's conditioning): a
  // sanity bound of 100 rtol, at most 1e-3 with the schema's rtol <= 1e-5, refuses a solve that
  // did not really reduce the residual.
  const double limit = report.iterative ? std::max(1e-6, 100.0 * report.iterative->rtol) : 1e-6;
  if (report.relative_residual > limit)
    throw NumericalError(report.solver + ": relative residual " + std::to_string(report.relative_residual) +
                         (report.iterative ? " after the iterative solve" : " after the direct solve") +
                         "; the system is singular or very ill-conditioned." + singular_hint());
}

}  // namespace xefg
