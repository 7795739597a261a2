// Quasi-static nonlinear solids: load time t ∈ [0, t_end] drives prescribed motions; each step
// is solved by Newton's method with a backtracking line search, from the committed state of the
// last converged step. One linear solver (the scene's: SuiteSparse or PETSc) serves every Newton
// iteration and load step of a QuasiStaticSolver: the tangent's pattern is fixed by the
// discretisation, so the solver keeps its pattern-dependent set-up (symbolic analysis; PETSc's
// matrix, KSP and, by its reuse rule, preconditioner) and a re-discretisation, which makes a
// new QuasiStaticSolver, starts a new one. The residual is the sum of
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
#include "framework/assembly/solid_solver.hpp"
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

template <int dim>
class QuasiStaticSolver final : public SolidSolver<dim> {
 public:
  QuasiStaticSolver(const Approximation<dim>& approximation, const Mesh<dim>& boundary_mesh,
                    const QuadratureScheme<dim>& domain, const DofMap& dofs, ElasticModel model, MaterialMap material,
                    std::vector<NonlinearTerm<dim>> terms, std::vector<PrescribedMotion<dim>> motions,
                    const BcOptions& bc, const SolverOptions& solver, NewtonOptions newton);
  ~QuasiStaticSolver() override;

  /// Newton from the committed state to load time t; commits on convergence, else reverts.
  NewtonReport advance(double t);
  [[nodiscard]] double time() const override { return time_; }
  [[nodiscard]] const Vector& u() const override { return u_; }
  /// Replaces the committed unknowns (restart, remap).
  void set_u(const Vector& u, double t) override { u_ = u, time_ = t, previous_u_.resize(0); }
  /// The solver's restartable state, and its restoration on a solver built on the same
  /// discretisation (bit for bit the same continuation).
  [[nodiscard]] SolverSnapshot snapshot() const override;
  void restore(const SolverSnapshot& s) override;
  [[nodiscard]] QuadratureState& state(std::size_t term) override { return states_[term]; }
  [[nodiscard]] const QuadratureState& state(std::size_t term) const override { return states_[term]; }
  /// The force each prescribed motion's boundary exerts on the body at the committed state.
  [[nodiscard]] const std::vector<Vec<dim>>& reactions() const override { return reactions_; }
  /// The force a term exerts on the body at the committed state, −Σ_a r_a (a tool's contact
  /// force; partition of unity makes it the sum of the point forces).
  [[nodiscard]] Vec<dim> term_force(std::size_t term) override;
  /// run_load_steps on this solver.
  LoadStepReport run_steps(const StepControl& control, const StepCallback& on_step) override;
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
  /// The linear solver kept across iterations and steps, made for linear_positive_definite_;
  /// remade when that changes (the fallback to LU, a restore).
  std::unique_ptr<LinearSolver> linear_;
  bool linear_positive_definite_ = false;
  std::vector<Vec<dim>> reactions_;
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
