#include "framework/assembly/quasi_static.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "framework/assembly/rigid_body_modes.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"

namespace xefg {

template <int dim>
QuasiStaticSolver<dim>::QuasiStaticSolver(const Approximation<dim>& approximation, const Mesh<dim>& boundary_mesh,
                                          const QuadratureScheme<dim>& domain, const DofMap& dofs, ElasticModel model,
                                          MaterialMap material, std::vector<NonlinearTerm<dim>> terms,
                                          std::vector<PrescribedMotion<dim>> motions, const BcOptions& bc,
                                          const SolverOptions& solver, NewtonOptions newton)
    : approximation_(approximation),
      boundary_mesh_(boundary_mesh),
      domain_(domain),
      dofs_(dofs),
      model_(model),
      material_(std::move(material)),
      terms_(std::move(terms)),
      motions_(std::move(motions)),
      bc_(bc),
      solver_(solver),
      newton_(newton) {
  if (bc.method == "nitsche" || bc.method == "lagrange")
    throw InputError("bc.method = '" + bc.method +
                     "' is not available for nonlinear solids (its terms are linear-elastic); use direct (FE), "
                     "transformation (EFG) or penalty");
  assembler_ = std::make_unique<Assembler<dim>>(approximation, dofs, solver.n_threads);
  bc_method_ = make_bc_method<dim>(bc);
  std::vector<DirichletCondition<dim>> shapes_only;
  for (const auto& m : motions_) shapes_only.push_back({m.boundary, m.mask, {}});
  const BcContext<dim> context{model_, material_, boundary_mesh_, domain_, *assembler_, bc_.quadrature_degree};
  bc_schemes_ = bc_method_->pattern_schemes(shapes_only, context);
  std::vector<const QuadratureScheme<dim>*> all;
  for (const auto& t : terms_) {
    if (!t.integrand->uses_cell_context())
      throw Error("QuasiStaticSolver: term '" + t.integrand->name() + "' is not a nonlinear (cell-context) term");
    all.push_back(t.scheme);
    states_.emplace_back(*t.scheme, *t.integrand);
  }
  for (const auto& s : bc_schemes_) all.push_back(s.get());
  assembler_->build_pattern(all);
  u_ = Vector::Zero(dofs.n_field_dofs());
  reactions_.assign(motions_.size(), Vec<dim>::Zero());
}

template <int dim>
QuasiStaticSolver<dim>::~QuasiStaticSolver() = default;

template <int dim>
Vec<dim> QuasiStaticSolver<dim>::value_at(const Vec<dim>& X, const Vector& u) const {
  return field_value_at(approximation_, dofs_, X, u);
}

template <int dim>
LoadStepReport QuasiStaticSolver<dim>::run_steps(const StepControl& control, const StepCallback& on_step) {
  return run_load_steps(*this, control, on_step);
}

template <int dim>
std::vector<DirichletCondition<dim>> QuasiStaticSolver<dim>::conditions(double t, const Vector& u,
                                                                        bool increments) const {
  std::vector<DirichletCondition<dim>> out;
  for (const auto& m : motions_) {
    auto g = m.value;
    if (increments)
      out.push_back(
          {m.boundary, m.mask, [this, g, t, &u](const Vec<dim>& X) { return Vec<dim>(g(X, t) - value_at(X, u)); }});
    else
      out.push_back({m.boundary, m.mask, [g, t](const Vec<dim>& X) { return g(X, t); }});
  }
  return out;
}

template <int dim>
bool QuasiStaticSolver<dim>::assemble(const Vector& u, double t, SparseMatrix* K, Vector& residual,
                                      NewtonReport& report) {
  if (K) {
    if (K->nonZeros() == 0) *K = assembler_->make_matrix();
    std::fill(K->valuePtr(), K->valuePtr() + K->nonZeros(), 0.0);
  }
  residual.setZero(dofs_.n_field_dofs());
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    assembler_->add(*terms_[i].scheme, *terms_[i].integrand, K, &residual, u, &states_[i], t);
    (terms_[i].label == "contact" ? report.contact_seconds : report.assembly_seconds) += seconds_since(t0);
  }
  return residual.allFinite();
}

template <int dim>
Vec<dim> nonlinear_term_force(const Assembler<dim>& assembler, const NonlinearTerm<dim>& term, const Vector& u,
                              QuadratureState& state, double t) {
  Vector r = Vector::Zero(u.size());
  assembler.add(*term.scheme, *term.integrand, nullptr, &r, u, &state, t);
  state.revert();
  Vec<dim> force = Vec<dim>::Zero();
  for (Index i = 0; i < r.size(); ++i) force[i % dim] -= r[i];
  return force;
}

template <int dim>
Vec<dim> QuasiStaticSolver<dim>::term_force(std::size_t term) {
  return nonlinear_term_force(*assembler_, terms_[term], u_, states_[term], time_);
}

template <int dim>
SolverSnapshot QuasiStaticSolver<dim>::snapshot() const {
  SolverSnapshot s;
  s.u = u_, s.previous_u = previous_u_, s.time = time_, s.previous_time = previous_time_, s.indefinite = indefinite_;
  for (const auto& state : states_) s.committed.push_back(state.committed_values());
  return s;
}

template <int dim>
void QuasiStaticSolver<dim>::restore(const SolverSnapshot& s) {
  if (s.u.size() != u_.size() || (s.previous_u.size() != 0 && s.previous_u.size() != u_.size()) ||
      s.committed.size() != states_.size())
    throw InputError("restart: the saved state does not fit this discretisation");
  for (std::size_t k = 0; k < states_.size(); ++k) {
    if (s.committed[k].size() != states_[k].committed_values().size())
      throw InputError("restart: the saved history does not fit this discretisation");
    states_[k].committed_values() = s.committed[k];
    states_[k].revert();
  }
  u_ = s.u, previous_u_ = s.previous_u, time_ = s.time, previous_time_ = s.previous_time;
  indefinite_ = s.indefinite;
}

template <int dim>
NewtonReport QuasiStaticSolver<dim>::advance(double t) {
  NewtonReport report;
  for (auto& s : states_) s.revert();
  const Index n = dofs_.n_field_dofs();
  Vector u = u_, residual, previous_u = u_, correction;
  if (newton_.extrapolate && previous_u_.size() == u_.size() && time_ > previous_time_)
    u += ((t - time_) / (time_ - previous_time_)) * (u_ - previous_u_);
  SparseMatrix K;
  const BcContext<dim> context{model_, material_, boundary_mesh_, domain_, *assembler_, bc_.quadrature_degree};
  MatrixTraits traits;  // the first choice: Cholesky for a symmetric tangent, until it fails once
  bool symmetric = newton_.symmetric_tangent;
  for (const auto& term : terms_) symmetric = symmetric && term.integrand->symmetric_tangent();
  traits.symmetric = symmetric;
  traits.positive_definite = symmetric && !indefinite_;
  if (!linear_ || linear_positive_definite_ != traits.positive_definite) {
    // After the fallback (indefinite_, also from a restored snapshot): UMFPACK, as it chose.
    linear_ = indefinite_    ? make_linear_solver("umfpack", traits)
              : solver_.make ? solver_.make(traits)
                             : make_linear_solver(solver_.solver, traits);
    linear_positive_definite_ = traits.positive_definite;
    ++report.linear_solvers_made;
  }
  // The near-null space an algebraic multigrid reads: the rigid motions of the current
  // configuration. The axisymmetric model has no rigid motion but the axial translation: there
  // only the block size (dim) is given, and GAMG takes its default, the constants of each component.
  const bool axisymmetric = model_ == ElasticModel::Axisymmetric;
  double assembly_before_solve = 0.0;  // of the iteration being solved, line-search re-assemblies included
  double previous = std::numeric_limits<double>::infinity();
  double step = 1.0;
  int halvings = 0;
  for (int k = 0;; ++k) {
    const double assembled_before = report.assembly_seconds + report.contact_seconds;
    const bool finite = assemble(u, t, &K, residual, report);
    assembly_before_solve += report.assembly_seconds + report.contact_seconds - assembled_before;
    if (!finite) {
      if (k >= 1 && halvings < newton_.max_line_search) {  // backtrack into the admissible region
        step *= 0.5, ++halvings;
        u = previous_u + step * correction;
        continue;
      }
      report.failure = "a point's deformation gradient has J <= 0 (or the residual is not finite)";
      break;
    }
    LinearSystem sys;
    sys.K = K;
    sys.f = -residual;
    sys.n_field_dofs = n;
    const auto bc_start = std::chrono::steady_clock::now();
    const auto increment_conditions = conditions(t, u, true);
    bc_method_->impose(increment_conditions, context, sys);
    report.bc_seconds += seconds_since(bc_start);
    const double scale = std::max(residual.norm(), std::numeric_limits<double>::min());
    if (k > 0) {
      const double r = sys.f.head(n).norm() / scale;
      if (k >= 2 && r > previous && halvings < newton_.max_line_search) {  // line search: halve the correction
        step *= 0.5, ++halvings;
        u = previous_u + step * correction;
        continue;
      }
      report.residuals.push_back(r);
      previous = r;
      if (r <= newton_.tolerance) {
        report.converged = true;
        const Vector zero = Vector::Zero(sys.K.rows());
        reactions_ = bc_method_->reactions(conditions(t, u, false), context, sys, zero, u);
        for (auto& s : states_) s.commit();
        previous_u_ = u_, previous_time_ = time_;
        u_ = u;
        time_ = t;
        return report;
      }
    }
    if (report.iterations >= newton_.max_iterations) {
      report.failure = "no convergence in " + std::to_string(newton_.max_iterations) + " iterations (residual " +
                       std::to_string(previous) + ")";
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    Vector x;
    SolveReport solve_report;
    try {
      if (linear_->wants_rigid_body_modes())
        linear_->set_rigid_body_modes(axisymmetric ? Matrix() : rigid_body_modes<dim>(approximation_, dofs_, sys.K, &u),
                                      dim);
      try {
        x = linear_->solve(sys.K, sys.f, solve_report);
      } catch (const NumericalError& e) {
        if (!traits.positive_definite) throw;
        report.linear_fallback = e.what();
        // Not positive definite (softening, contact): UMFPACK's LU from now on, whatever the
        // scene chose (an SPD-only solver refuses the general system at construction).
        traits.symmetric = traits.positive_definite = false;
        indefinite_ = true;
        linear_ = make_linear_solver("umfpack", traits);
        linear_positive_definite_ = false;
        ++report.linear_solvers_made;
        solve_report = SolveReport{};
        x = linear_->solve(sys.K, sys.f, solve_report);
      }
    } catch (const NumericalError& e) {
      report.failure = std::string("linear solve failed: ") + e.what();
      break;
    }
    report.solve_seconds += seconds_since(t0);
    report.linear_solver = linear_->name();
    NewtonIterationRecord record;
    record.assembly_seconds = assembly_before_solve;
    record.setup_seconds = solve_report.factor_seconds;
    record.solve_seconds = solve_report.solve_seconds;
    record.linear_iterations = solve_report.iterative ? solve_report.iterative->iterations : 0;
    record.pattern_setup = solve_report.pattern_setup;
    record.preconditioner_setup = solve_report.preconditioner_setup;
    report.linear.push_back(record);
    assembly_before_solve = 0.0;
    ++report.iterations;
    correction = x.head(n);
    if (sys.transform.rows() > 0) correction = sys.transform * correction;
    previous_u = u;
    step = 1.0, halvings = 0;
    u += correction;
  }
  for (auto& s : states_) s.revert();
  return report;
}

template <int dim>
LoadStepReport run_load_steps(QuasiStaticSolver<dim>& solver, const StepControl& control,
                              const std::function<bool(const StepRecord&)>& on_step) {
  LoadStepReport out;
  out.time_reached = solver.time();  // a continued run (after a re-discretisation) starts there
  double h = control.initial_step;
  int cutbacks = 0;
  int solvers_made = 0;  // by failed attempts too: counted in the next converged step's record
  const double end = control.end_time, eps = 1e-12 * std::max(1.0, std::abs(end));
  while (solver.time() < end - eps) {
    const double t = next_load_time(solver.time(), h, control);
    NewtonReport newton = solver.advance(t);
    solvers_made += newton.linear_solvers_made;
    if (!newton.converged) {
      ++cutbacks, ++out.cutbacks;
      out.failure = "t = " + std::to_string(t) + ": " + newton.failure;
      h *= 0.5;
      if (h < control.min_step) {
        out.time_reached = solver.time();
        out.failure += "; the step fell below the minimum " + std::to_string(control.min_step);
        return out;
      }
      continue;
    }
    StepRecord record;
    record.step = ++out.steps;
    record.step_size = t - out.time_reached;
    record.time = t;
    record.cutbacks = cutbacks;
    out.iterations += newton.iterations;
    newton.linear_solvers_made = std::exchange(solvers_made, 0);
    record.newton = std::move(newton);
    out.time_reached = t;
    cutbacks = 0;
    if (record.newton.iterations <= control.easy_iterations) h = std::min(h * control.growth, control.max_step);
    record.next_step = h;
    if (on_step && !on_step(record) && solver.time() < end - eps) {
      out.stopped = true;
      return out;
    }
  }
  out.completed = true;
  out.failure.clear();
  return out;
}

template Vec<2> nonlinear_term_force<2>(const Assembler<2>&, const NonlinearTerm<2>&, const Vector&, QuadratureState&,
                                        double);
template Vec<3> nonlinear_term_force<3>(const Assembler<3>&, const NonlinearTerm<3>&, const Vector&, QuadratureState&,
                                        double);
template class QuasiStaticSolver<2>;
template class QuasiStaticSolver<3>;
template LoadStepReport run_load_steps<2>(QuasiStaticSolver<2>&, const StepControl&,
                                          const std::function<bool(const StepRecord&)>&);
template LoadStepReport run_load_steps<3>(QuasiStaticSolver<3>&, const StepControl&,
                                          const std::function<bool(const StepRecord&)>&);

}  // namespace xefg
