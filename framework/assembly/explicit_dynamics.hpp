// Explicit dynamics of nonlinear solids with a lumped mass: M a = −r(u, t) − Cᵀλ − αMv on the
// same nonlinear terms (finite-strain solid, tool contact) and histories as the quasi-static
// solver, the state y = (u, v) integrated by the leapfrog (central differences, LS-DYNA's
// scheme) or one of ARKODE's ERKStep tables (framework/time/explicit_integrator). Histories
// are committed after every step, at the step's final state.
// Mass: the row sum m_I = ∫ρN_I dV (measure 2πR when axisymmetric; partition of unity makes it
// the consistent mass's row sum, for FE and MLS alike); a non-positive m_I is refused.
// Prescribed motions are collocation constraints C u = g(X_p, t) at the nodes p of their
// boundary groups (unit rows for FE, the MLS values at the node for EFG: the constraint of the
// transformation method), imposed on the accelerations: C a = g̈, λ = S⁻¹(C M⁻¹ f − g̈) with
// S = C M⁻¹ Cᵀ set up once (C and M are constant on the reference): CHOLMOD's factor, or with a
// PETSc [solver] its kept CG + Jacobi, warm-started from the last λ (FixedSpdSolve). With a
// consistent start (C v = ġ) the positions follow g exactly for motions quadratic in time.
// Stable step: 2/ω_max with ω_max² ≤ max_I Σ_J |K_IJ| / m_I (Gershgorin on M⁻¹K, an upper bound
// of the undamped system's highest frequency; constraints only lower it) times a safety factor,
// from the tangent at the committed state, recomputed every n steps.
// Energies (LS-DYNA's glstat): kinetic ½vᵀMv, internal ∫r_solidᵀdu (the terms not labelled
// "contact"), damping ∫(αMv)ᵀdu and the external work of the prescribed motions and the tools,
// ∫(−Cᵀλ − r_contact)ᵀdu, accumulated by the trapezoidal rule per step.
// Element erosion (optional, LS-DYNA's *MAT_ADD_EROSION shape; ErosionRule): after each step a
// cell of a finite-strain solid (built with track_erosion()) is deleted when a named history
// field of its material, or its principal engineering strain, reaches the threshold at any of
// its points (or at all of them); it then adds no force and no stiffness, and its nodes keep
// their mass (free nodes fly on, as in LS-DYNA). The forces are re-evaluated at once, so the next
// step's trapezoid starts from the eroded state and the balance closes as before. The eroded
// cells' internal energy (their points' work Σ w_q W_q at deletion: the erosion energy) stays
// in `internal`; ExplicitEnergies reports it and the count.
// Free rigid tools (set_free_tool; a projectile): a tool whose translation is integrated with the
// body by the same leapfrog from the contact force its term exerts, m A = −F_body (so the total
// momentum is conserved to round-off); its kinetic energy is in `kinetic`, its launch energy
// ½ m V₀² and the contact work on it in `external` (the balance then misses only the penalty's
// stored energy ½ ε Σ w d² while in contact).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "framework/assembly/free_tool_motion.hpp"
#include "framework/assembly/quasi_static.hpp"
#include "framework/assembly/solid_solver.hpp"
#include "framework/solvers/linear_solver.hpp"
#include "framework/time/explicit_integrator.hpp"

namespace xefg {

/// When a cell erodes (the header); an empty field: never.
struct ErosionRule {
  std::string
      field;  ///< a history field of the solid's material ("plastic_strain", "damage", ...) or "principal_strain"
  double threshold = 0.0;   ///< > 0
  bool all_points = false;  ///< erode when every point reaches it (false: any point)
};

template <int dim>
class FiniteStrainSolid;

struct ExplicitDynamicsOptions {
  double density = 0.0;                ///< mass per reference volume, in the scene's units
  double mass_scaling = 1.0;           ///< factor on the density (quasi-static explicit runs)
  double damping = 0.0;                ///< α of the mass-proportional damping αMv [1 / s]
  double seconds_per_load_time = 1.0;  ///< the motions g(X, t) take load time t = τ / this
  double safety = 0.9;                 ///< fraction of the stable step taken
  int stable_step_every = 50;          ///< the stable step is recomputed every n steps
  int n_threads = 1;                   ///< assembly threads
  ErosionRule erosion;                 ///< element erosion (none by default)
  /// The scene's linear solver, whose LinearSolver::prepare_fixed_spd sets up the constraint
  /// system S (CHOLMOD's factor for the direct solvers, CG + Jacobi for PETSc's); empty: CHOLMOD.
  std::function<std::unique_ptr<LinearSolver>(const MatrixTraits&)> constraint_solver;
  /// The integrator; fixed_step and max_step are physical seconds (0: the stable step).
  ExplicitOptions integrator = leapfrog();
  static ExplicitOptions leapfrog() {
    ExplicitOptions o;
    o.method = ExplicitMethod::Leapfrog;
    return o;
  }
};

struct ExplicitEnergies {
  double kinetic = 0.0, internal = 0.0, damping = 0.0, external = 0.0;
  long eroded_elements = 0;  ///< cells deleted by the erosion rule
  double erosion = 0.0;      ///< the internal energy those cells held at deletion (part of `internal`)
  /// |E_kin + E_int + E_damp − W_ext| over the largest of them (0 when all are 0).
  [[nodiscard]] double balance_error() const;
};

struct ExplicitReport {
  long steps = 0;  ///< integrator steps in this advance
  long rhs_evaluations = 0;
  double stable_step = 0.0;  ///< the last stable step [s]
  double last_step = 0.0;    ///< the last step taken [s]
  double assembly_seconds = 0.0, contact_seconds = 0.0, constraint_seconds = 0.0, stable_step_seconds = 0.0;
};

template <int dim>
class ExplicitSolidSolver final : public ExplicitSystem, public SolidSolver<dim> {
 public:
  ExplicitSolidSolver(const Approximation<dim>& approximation, const Mesh<dim>& boundary_mesh,
                      const QuadratureScheme<dim>& domain, const DofMap& dofs, ElasticModel model,
                      std::vector<NonlinearTerm<dim>> terms, std::vector<PrescribedMotion<dim>> motions,
                      ExplicitDynamicsOptions options);
  ~ExplicitSolidSolver() override;
  ExplicitSolidSolver(const ExplicitSolidSolver&) = delete;
  ExplicitSolidSolver& operator=(const ExplicitSolidSolver&) = delete;

  /// Steps from the current load time to t (the last step shortened to land on it), committing
  /// the histories after each. Throws NumericalError (a point with J ≤ 0, a failed step); the
  /// solver then holds the last completed step.
  ExplicitReport advance(double t);
  [[nodiscard]] double time() const override { return time_; }  ///< load time
  [[nodiscard]] const Vector& u() const override { return u_; }
  /// Positions u at load time t; the velocity is kept (when it fits) and projected anew.
  void set_u(const Vector& u, double t) override;
  [[nodiscard]] const Vector& velocity() const { return v_; }
  [[nodiscard]] const Vector& lumped_mass() const { return mass_; }
  /// Sets the velocity, projected onto the motions' rates (C v = ġ) with the least kinetic
  /// energy change; the constructor starts from v = 0 projected so.
  void set_velocity(const Vector& v);
  [[nodiscard]] double stable_step();                                   ///< [s], at the committed state
  [[nodiscard]] double current_stable_step() const { return stable_; }  ///< the last one computed [s]
  [[nodiscard]] const ExplicitEnergies& energies() const { return energies_; }
  /// Continues the energy account of an earlier discretisation (the kinetic energy is this one's).
  void set_energies(const ExplicitEnergies& e);
  /// The force each prescribed motion's boundary exerts on the body (−Σ λ), and each term's
  /// (a tool's contact force, −Σ_a r_a): at the end of the last advance, from the least-squares
  /// line through their history over it (filtering the ringing of explicit contact without the
  /// lag of a plain mean); after a restart or a new velocity, the values at that state.
  [[nodiscard]] const std::vector<Vec<dim>>& reactions() const override { return reactions_; }
  [[nodiscard]] Vec<dim> term_force(std::size_t term) override;
  [[nodiscard]] QuadratureState& state(std::size_t term) override { return states_[term]; }
  [[nodiscard]] const QuadratureState& state(std::size_t term) const override { return states_[term]; }
  /// Bit for bit with the leapfrog (the snapshot holds its cached rate and the last forces);
  /// ARKODE restarts its step-size history.
  [[nodiscard]] SolverSnapshot snapshot() const override;
  void restore(const SolverSnapshot& s) override;
  /// advance() to a record every control.max_step of load time (and at the stop times); a
  /// record's "iterations" are the integrator steps since the last one.
  LoadStepReport run_steps(const StepControl& control, const StepCallback& on_step) override;
  [[nodiscard]] Index n_constraints() const { return static_cast<Index>(rows_.size()); }
  /// The constraint system's solver (null without constraints).
  [[nodiscard]] const FixedSpdSolve* constraint_solver() const { return S_.get(); }
  /// Makes the tool of term `term` free: its state (mass > 0, displacement, velocity) is
  /// integrated from now on (the leapfrog only: InputError otherwise); the launch energy
  /// ½ m V² joins `external`. The state must outlive the solver; its tool reads motion().
  void set_free_tool(std::size_t term, std::shared_ptr<FreeToolMotion<dim>> tool);

  // ExplicitSystem (physical time τ)
  void rhs(double tau, const double* y, double* ydot) override;
  double stable_step(double tau, const double* y) override;
  [[nodiscard]] std::size_t n_positions() const override { return static_cast<std::size_t>(n_); }

 private:
  struct Row {
    std::size_t motion;
    int component;
    Vec<dim> X;
  };
  /// g, ġ and g̈ (per physical second) of every constraint row at load time t.
  void motion_values(double t, Vector& g, Vector* rate, Vector* acceleration) const;
  /// r(u) into residual_ (trial histories written), and the accelerations into a; λ kept.
  void forces(double tau, const double* y, double* a);
  /// After y_ changed between steps: the integrator restarts, the forces (for the energies)
  /// and the reactions are those of y_.
  void restart_integration();
  void set_reported_forces(const std::vector<Vec<dim>>& forces);
  /// The erosion rule after a committed step: marks the cells that reached it; true when any did.
  bool erode_cells();
  /// The eroded count and energy from the states (after a restore).
  void count_eroded();
  struct FreeTool {
    std::size_t term;
    std::shared_ptr<FreeToolMotion<dim>> state;
    Vec<dim> acceleration_now = Vec<dim>::Zero();  ///< −F_body / m of the last evaluation
  };
  /// The free tools' accelerations of the last evaluation become their committed ones.
  void accept_tool_accelerations();
  [[nodiscard]] double kinetic_energy() const;
  [[nodiscard]] Vec<dim> component_sums(const Vector& v) const;

  struct ErodingTerm {
    std::size_t term;
    const FiniteStrainSolid<dim>* solid;
    int field;  ///< the history index, or −1: the principal strain
  };
  std::vector<NonlinearTerm<dim>> terms_;
  std::vector<PrescribedMotion<dim>> motions_;
  std::vector<ErodingTerm> eroding_;
  std::vector<FreeTool> free_tools_;
  ElasticModel model_;
  ExplicitDynamicsOptions options_;
  std::unique_ptr<Assembler<dim>> assembler_;
  std::vector<QuadratureState> states_;
  Index n_ = 0;
  Vector mass_, inverse_mass_;
  std::vector<Row> rows_;
  SparseMatrix C_;  ///< constraint rows × field dofs
  std::unique_ptr<FixedSpdSolve> S_;
  Vector y_, u_, v_;                 ///< the integrator's state (u, v), and u, v of the last completed step
  Vector residual_, tool_residual_;  ///< the last evaluation: the solid's terms and the "contact" terms
  Vector work_u_, lambda_, g_, g_acceleration_, constraint_force_;
  double time_ = 0.0;  ///< load time
  double stable_ = 0.0;
  double target_ = 0.0;  ///< physical time the advance in progress ends at
  long steps_since_stable_ = 0;
  std::unique_ptr<ExplicitIntegrator> integrator_;
  ExplicitEnergies energies_;
  std::vector<Vec<dim>> reactions_;
  std::vector<Vec<dim>> forces_now_;  ///< the last evaluation's forces: the motions', then the terms'
  std::vector<Vec<dim>> reported_;    ///< their means over the last advance (same layout)
  ExplicitReport* report_ = nullptr;  ///< timings of the advance in progress
};

/// The most explicit steps a run may plan: more is almost surely a mistaken duration (1e8 steps
/// take hours even on a small mesh).
inline constexpr double max_explicit_steps = 1e8;

/// InputError naming duration_key when duration_s needs more than max_explicit_steps of step_s
/// (the stable step at the start: a lower bound, as the stable step shrinks as a body deforms);
/// hint says what to change instead.
void check_explicit_step_count(double duration_s, double step_s, const std::string& duration_key,
                               const std::string& hint);

extern template class ExplicitSolidSolver<2>;
extern template class ExplicitSolidSolver<3>;

}  // namespace xefg
