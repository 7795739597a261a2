// What a driver of a nonlinear solid (a forming run) reads of its solver, whichever integrates
// it: the quasi-static Newton solver or explicit dynamics. Both hold the committed unknowns u
// (field dofs, on the reference of the discretisation) at a load time, the integration-point
// history of each term, the motions' reactions and the terms' forces, a restartable snapshot,
// and step from the current load time towards the end of the load with records on the way.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "framework/approx/approximation.hpp"
#include "framework/assembly/quadrature_state.hpp"
#include "framework/field/dof_map.hpp"

namespace xefg {

/// What a restart needs of a solver besides its discretisation: the committed and the previous
/// unknowns (the extrapolated start), their times, the sticky LU choice and every term's
/// committed history; explicit dynamics adds the velocity and its integrator's scalars.
struct SolverSnapshot {
  Vector u, previous_u;
  double time = 0.0, previous_time = 0.0;
  bool indefinite = false;
  std::vector<std::vector<double>> committed;  ///< per term
  Vector velocity;                             ///< explicit dynamics (empty for quasi-static)
  std::vector<double> scalars;                 ///< explicit dynamics: stable step, its age, the energies
  std::vector<double> evaluation;              ///< explicit dynamics: the last forces and integrator rate
};

struct StepControl {
  double end_time = 1.0;
  double initial_step = 0.02;
  double min_step = 1e-4;
  /// Quasi-static: the largest load step. Explicit dynamics: the load time between records.
  double max_step = 0.02;
  double growth = 1.5;      ///< step growth after an easy step
  int easy_iterations = 4;  ///< a step that converged in at most this many iterations is easy
  /// Load times the stepping lands on exactly (snapshots at given strokes), increasing; a step
  /// that would pass one is shortened to it (and one that would stop just short is lengthened).
  std::vector<double> stop_times;
};

/// One Newton iteration's linear system: the time of each stage and what the linear solver set up
/// for it (a solver kept across iterations redoes only what changed).
struct NewtonIterationRecord {
  double assembly_seconds = 0.0;  ///< tangent and residual of every term (with line-search re-assemblies)
  double setup_seconds = 0.0;     ///< numeric factorisation, or the matrix copy and preconditioner set-up
  double solve_seconds = 0.0;     ///< triangular solves, or the Krylov iterations
  int linear_iterations = 0;      ///< Krylov iterations (0: a direct solve)
  bool pattern_setup = false;     ///< a new pattern: symbolic analysis, or the PETSc matrix's structure
  bool preconditioner_setup = false;
};

/// One Newton solve (quasi-static), or the explicit steps between two records.
struct NewtonReport {
  bool converged = false;
  int iterations = 0;                         ///< assemblies with a solve (explicit: integrator steps)
  std::vector<double> residuals;              ///< relative residual of iterations 1, 2, … (after each correction)
  double assembly_seconds = 0.0;              ///< domain terms
  double contact_seconds = 0.0;               ///< the terms labelled "contact"
  double solve_seconds = 0.0;                 ///< linear solves (explicit: the constraint solves)
  double bc_seconds = 0.0;                    ///< imposing the essential conditions (explicit: the stable step)
  std::string failure;                        ///< why it did not converge
  std::vector<NewtonIterationRecord> linear;  ///< per solved iteration (quasi-static)
  std::string linear_solver;                  ///< the linear solver's name (quasi-static)
  int linear_solvers_made = 0;                ///< solver objects made in this solve (0: the one kept from before)
  std::string linear_fallback;                ///< why the SPD solver gave way to LU in this solve (empty: it did not)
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

using StepCallback = std::function<bool(const StepRecord&)>;

/// The next load time to step to from `now` with step h: the end or the next stop time if
/// sooner, and no sliver of a step (< h / 4) left before it.
inline double next_load_time(double now, double h, const StepControl& control) {
  const double eps = 1e-12 * std::max(1.0, std::abs(control.end_time));
  double target = control.end_time;
  for (const double stop : control.stop_times)
    if (stop > now + eps && stop < target) target = stop;
  const double t = std::min(now + h, target);
  return target - t < 0.25 * h ? target : t;
}

template <int dim>
class SolidSolver {
 public:
  virtual ~SolidSolver() = default;
  [[nodiscard]] virtual double time() const = 0;  ///< load time of the committed state
  [[nodiscard]] virtual const Vector& u() const = 0;
  /// Replaces the committed unknowns (a remap: the body at rest in its new reference).
  virtual void set_u(const Vector& u, double t) = 0;
  [[nodiscard]] virtual SolverSnapshot snapshot() const = 0;
  /// On a solver built on the same discretisation: the same continuation, bit for bit.
  virtual void restore(const SolverSnapshot& s) = 0;
  [[nodiscard]] virtual QuadratureState& state(std::size_t term) = 0;
  [[nodiscard]] virtual const QuadratureState& state(std::size_t term) const = 0;
  /// The force each prescribed motion's boundary exerts on the body at the committed state.
  [[nodiscard]] virtual const std::vector<Vec<dim>>& reactions() const = 0;
  /// The force a term exerts on the body at the committed state (a tool's contact force).
  [[nodiscard]] virtual Vec<dim> term_force(std::size_t term) = 0;
  /// Steps from time() to control.end_time, calling on_step after each record, which returns
  /// false to stop there. Never throws for a failed step: the report says where and why the
  /// run stopped, and the solver holds the last completed state.
  virtual LoadStepReport run_steps(const StepControl& control, const StepCallback& on_step) = 0;
};

/// u_h(X) = Σ_I N_I(X) u_I of a vector field with dim components.
template <int dim>
Vec<dim> field_value_at(const Approximation<dim>& approximation, const DofMap& dofs, const Vec<dim>& X,
                        const Vector& u) {
  thread_local ShapeSet<dim> shapes;
  approximation.evaluate(X, {}, shapes);
  Vec<dim> v = Vec<dim>::Zero();
  for (int a = 0; a < shapes.size(); ++a)
    for (int k = 0; k < dim; ++k)
      v[k] += shapes.values[static_cast<std::size_t>(a)] * u[dofs.dof(shapes.ids[static_cast<std::size_t>(a)], k)];
  return v;
}

}  // namespace xefg
