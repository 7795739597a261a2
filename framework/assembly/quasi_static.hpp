// Quasi-static nonlinear solids: load time t ∈ [0, t_end] drives prescribed motions; each step
// is solved by Newton's method on the SuiteSparse direct solvers with a backtracking line
// search, from the committed state of the last converged step. The residual is the sum of
// nonlinear terms (a finite-strain solid on the domain, contact with tools on boundary points),
// each on its scheme with its own integration-point history (QuadratureState). Essential
// conditions are imposed on each Newton correction by the problem's BC method with the value
// g(X, t) − u_h(X), so the same code serves direct elimination (FE), the transformation method
// (EFG) and penalty; Nitsche and multipliers are refused (their terms are linear-elastic).
// run_load_steps() adds automatic cut-back: a failed step (no convergence, a point with
// J ≤ 0, a singular system) is retried from the committed state with half the step.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/assembly/essential_bc.hpp"
#include "framework/assembly/static_elasticity.hpp"

namespace xefg {

/// A prescribed motion u_k = g_k(X, t) on the components of a mask of a boundary group.
template <int dim>
struct PrescribedMotion {
  std::string boundary;
  ComponentMask<dim> mask = ComponentMask<dim>::all();
  std::function<Vec<dim>(const Vec<dim>& X, double t)> value = [](const Vec<dim>&, double) { return Vec<dim>::Zero(); };
};

/// A nonlinear term on its scheme (both outlive the solver).
template <int dim>
struct NonlinearTerm {
  const QuadratureScheme<dim>* scheme = nullptr;
  const Integrand<dim>* integrand = nullptr;
  std::string label;  ///< for timings ("solid", "contact")
};

/// The force a nonlinear term exerts on the body at u: −Σ_a r_a per component of its residual
/// (partition of unity makes it the sum of the point forces). The state's trial part is
/// reverted afterwards (its committed history is what the term reads).
template <int dim>
Vec<dim> nonlinear_term_force(const Assembler<dim>& assembler, const NonlinearTerm<dim>& term, const Vector& u,
                              QuadratureState& state, double t);

struct NewtonOptions {
  int max_iterations = 20;
  /// Converged when ‖r‖₂ ≤ tolerance · ‖f_int‖₂ (the residual of the free dofs against the
  /// internal force, reactions included).
  double tolerance = 1e-9;
  int max_line_search = 4;  ///< halvings of the correction when the residual grows
  /// Start each step from the linear extrapolation of the last two converged states (it
  /// saves Newton iterations under monotonic loading); else from the last converged state.
  bool extrapolate = true;
  /// The tangent is symmetric (the solid's variational F-bar form, frictionless contact): try
  /// the Cholesky factorisation first and fall back to LU when it is not positive definite.
  /// A term whose tangent is not symmetric (Integrand::symmetric_tangent: friction) means LU.
  bool symmetric_tangent = true;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;             ///< assemblies with a solve
  std::vector<double> residuals;  ///< relative residual of iterations 1, 2, … (after each correction)
  double assembly_seconds = 0.0;  ///< domain terms
  double contact_seconds = 0.0;   ///< the terms labelled "contact"
  double solve_seconds = 0.0;
  double bc_seconds = 0.0;  ///< imposing the essential conditions on each correction
  std::string failure;      ///< why it did not converge
};

/// What a restart needs of a solver besides its discretisation: the committed and the previous
/// unknowns (the extrapolated start), their times, the sticky LU choice and every term's
/// committed history.
struct SolverSnapshot {
  Vector u, previous_u;
  double time = 0.0, previous_time = 0.0;
  bool indefinite = false;
  std::vector<std::vector<double>> committed;  ///< per term
};

template <int dim>
class QuasiStaticSolver {
 public:
  QuasiStaticSolver(const Approximation<dim>& approximation, const Mesh<dim>& boundary_mesh,
                    const QuadratureScheme<dim>& domain, const DofMap& dofs, ElasticModel model, MaterialMap material,
                    std::vector<NonlinearTerm<dim>> terms, std::vector<PrescribedMotion<dim>> motions,
                    const BcOptions& bc, const SolverOptions& solver, NewtonOptions newton);
  ~QuasiStaticSolver();

  /// Newton from the committed state to load time t; commits on convergence, else reverts.
  NewtonReport advance(double t);
  [[nodiscard]] double time() const { return time_; }
  [[nodiscard]] const Vector& u() const { return u_; }
  /// Replaces the committed unknowns (restart, remap).
  void set_u(const Vector& u, double t) { u_ = u, time_ = t, previous_u_.resize(0); }
  /// The solver's restartable state, and its restoration on a solver built on the same
  /// discretisation (bit for bit the same continuation).
  [[nodiscard]] SolverSnapshot snapshot() const;
  void restore(const SolverSnapshot& s);
  [[nodiscard]] QuadratureState& state(std::size_t term) { return states_[term]; }
  [[nodiscard]] const QuadratureState& state(std::size_t term) const { return states_[term]; }
  /// The force each prescribed motion's boundary exerts on the body at the committed state.
  [[nodiscard]] const std::vector<Vec<dim>>& reactions() const { return reactions_; }
  /// The force a term exerts on the body at the committed state, −Σ_a r_a (a tool's contact
  /// force; partition of unity makes it the sum of the point forces).
  [[nodiscard]] Vec<dim> term_force(std::size_t term);
  /// The current value u_h(X) of the field at a point.
  [[nodiscard]] Vec<dim> value_at(const Vec<dim>& X, const Vector& u) const;
  [[nodiscard]] const Assembler<dim>& assembler() const { return *assembler_; }

 private:
  /// Tangent (when K) and residual at u; returns false when a term produced NaN.
  bool assemble(const Vector& u, double t, SparseMatrix* K, Vector& residual, NewtonReport& report);
  std::vector<DirichletCondition<dim>> conditions(double t, const Vector& u, bool increments) const;
  const Approximation<dim>& approximation_;
  const Mesh<dim>& boundary_mesh_;
  const QuadratureScheme<dim>& domain_;
  const DofMap& dofs_;
  ElasticModel model_;
  MaterialMap material_;
  std::vector<NonlinearTerm<dim>> terms_;
  std::vector<PrescribedMotion<dim>> motions_;
  BcOptions bc_;
  SolverOptions solver_;
  NewtonOptions newton_;
  std::unique_ptr<Assembler<dim>> assembler_;
  std::unique_ptr<EssentialBcMethod<dim>> bc_method_;
  std::vector<std::unique_ptr<QuadratureScheme<dim>>> bc_schemes_;
  std::vector<QuadratureState> states_;
  Vector u_, previous_u_;  ///< committed unknowns, and those of the step before (extrapolation)
  double time_ = 0.0, previous_time_ = 0.0;
  bool indefinite_ = false;  ///< a Cholesky factorisation failed once: LU for every later correction
  std::vector<Vec<dim>> reactions_;
};

struct StepControl {
  double end_time = 1.0;
  double initial_step = 0.02;
  double min_step = 1e-4;
  double max_step = 0.02;
  double growth = 1.5;      ///< step growth after an easy step
  int easy_iterations = 4;  ///< a step that converged in at most this many iterations is easy
  /// Load times the stepping lands on exactly (snapshots at given strokes), increasing; a step
  /// that would pass one is shortened to it (and one that would stop just short is lengthened).
  std::vector<double> stop_times;
};

struct StepRecord {
  int step = 0;
  double time = 0.0, step_size = 0.0;
  double next_step = 0.0;  ///< the step size the stepping tries next (what a restart continues with)
  NewtonReport newton;
  int cutbacks = 0;  ///< failed attempts before this step converged
};

struct LoadStepReport {
  bool completed = false;
  bool stopped = false;  ///< on_step asked to stop (e.g. for a re-discretisation)
  double time_reached = 0.0;
  int steps = 0, iterations = 0, cutbacks = 0;
  std::string failure;  ///< the last failed attempt's reason when not completed
};

/// Steps from solver.time() to control.end_time with cut-back; after each converged step calls
/// on_step, which returns false to stop there. Never throws for a failed step: the report says
/// where and why the run stopped, and the solver holds the last converged state.
template <int dim>
LoadStepReport run_load_steps(QuasiStaticSolver<dim>& solver, const StepControl& control,
                              const std::function<bool(const StepRecord&)>& on_step);

extern template Vec<2> nonlinear_term_force<2>(const Assembler<2>&, const NonlinearTerm<2>&, const Vector&,
                                               QuadratureState&, double);
extern template Vec<3> nonlinear_term_force<3>(const Assembler<3>&, const NonlinearTerm<3>&, const Vector&,
                                               QuadratureState&, double);
extern template class QuasiStaticSolver<2>;
extern template class QuasiStaticSolver<3>;

}  // namespace xefg
