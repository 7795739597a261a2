#include "framework/assembly/explicit_dynamics.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

#include "framework/assembly/finite_strain_solid.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"

namespace xefg {

namespace {

/// The lumped mass's integrand: ∫ρN_I dV per component (the consistent mass's row sum).
template <int dim>
class RowSumMass final : public Integrand<dim> {
 public:
  RowSumMass(double density, ElasticModel model) : density_(density), model_(model) {}
  [[nodiscard]] bool has_matrix() const override { return false; }
  [[nodiscard]] bool has_vector() const override { return true; }
  void add_cell_vector(const PointValues<dim>& pv, VectorRef fe) const override {
    for (int q = 0; q < pv.n_points(); ++q) {
      const double w = density_ * pv.JxW(q) * measure_factor(model_, pv.x(q)[0]);
      for (int a = 0; a < pv.n_shapes(); ++a)
        for (int k = 0; k < dim; ++k) fe[a * dim + k] += w * pv.shape(a, q);
    }
  }
  [[nodiscard]] std::string name() const override { return "row-sum-mass"; }

 private:
  double density_;
  ElasticModel model_;
};

}  // namespace

double ExplicitEnergies::balance_error() const {
  const double scale = std::max({std::abs(kinetic), std::abs(internal), std::abs(damping), std::abs(external)});
  return scale > 0.0 ? std::abs(kinetic + internal + damping - external) / scale : 0.0;
}

template <int dim>
ExplicitSolidSolver<dim>::ExplicitSolidSolver(const Approximation<dim>& approximation, const Mesh<dim>& boundary_mesh,
                                              const QuadratureScheme<dim>& domain, const DofMap& dofs,
                                              ElasticModel model, std::vector<NonlinearTerm<dim>> terms,
                                              std::vector<PrescribedMotion<dim>> motions,
                                              ExplicitDynamicsOptions options)
    : terms_(std::move(terms)), motions_(std::move(motions)), model_(model), options_(std::move(options)) {
  if (!(options_.density > 0.0)) throw InputError("explicit dynamics: the density must be positive");
  if (!(options_.mass_scaling > 0.0)) throw InputError("explicit dynamics: mass_scaling must be positive");
  if (!(options_.seconds_per_load_time > 0.0)) throw InputError("explicit dynamics: the duration must be positive");
  if (!(options_.safety > 0.0 && options_.safety <= 1.0))
    throw InputError("explicit dynamics: the step safety factor must lie in (0, 1]");
  if (options_.damping < 0.0) throw InputError("explicit dynamics: the damping must not be negative");
  n_ = dofs.n_field_dofs();
  assembler_ = std::make_unique<Assembler<dim>>(approximation, dofs, options_.n_threads);
  std::vector<const QuadratureScheme<dim>*> schemes{&domain};
  for (const auto& t : terms_) {
    if (!t.integrand->uses_cell_context())
      throw Error("ExplicitSolidSolver: term '" + t.integrand->name() + "' is not a nonlinear (cell-context) term");
    if (std::find(schemes.begin(), schemes.end(), t.scheme) == schemes.end()) schemes.push_back(t.scheme);
    states_.emplace_back(*t.scheme, *t.integrand);
  }
  assembler_->build_pattern(schemes);
  if (const ErosionRule& rule = options_.erosion; !rule.field.empty()) {
    if (!(rule.threshold > 0.0)) throw InputError("explicit dynamics: the erosion threshold must be positive");
    for (std::size_t i = 0; i < terms_.size(); ++i) {
      const auto* solid = dynamic_cast<const FiniteStrainSolid<dim>*>(terms_[i].integrand);
      if (!solid) continue;
      if (!solid->tracks_erosion())
        throw Error("explicit dynamics: erosion needs the solid built with track_erosion()");
      int field = -1;
      if (rule.field != "principal_strain") {
        const std::optional<int> index = solid->material().find_history(rule.field);
        if (!index) {
          std::string known = "principal_strain";
          for (const std::string& n : solid->material().history_names()) known += ", " + n;
          throw InputError("the erosion field '" + rule.field + "' is not a history field of the solid's law '" +
                           solid->material().name() + "' (known: " + known + ")");
        }
        field = *index;
      }
      eroding_.push_back({i, solid, field});
    }
    if (eroding_.empty()) throw InputError("explicit dynamics: erosion needs a finite-strain solid term");
  }

  mass_ = Vector::Zero(n_);
  assembler_->add(domain, RowSumMass<dim>(options_.density * options_.mass_scaling, model), nullptr, &mass_);
  const Index non_positive = (mass_.array() <= 0.0).count();
  if (non_positive > 0)
    throw InputError("explicit dynamics: " + std::to_string(non_positive / dim) +
                     " basis function(s) have a non-positive lumped mass ∫ρN dV (a row-sum lumping needs "
                     "functions whose integral is positive; use a larger support or another integration)");
  inverse_mass_ = mass_.cwiseInverse();

  // Constraint rows: one per node of a motion's group and masked component (the first motion
  // that names a node's component owns it), collocated through the approximation.
  std::set<std::pair<Index, int>> taken;
  std::vector<Eigen::Triplet<double, Index>> entries;
  ShapeSet<dim> shapes;
  for (std::size_t m = 0; m < motions_.size(); ++m) {
    if (!boundary_mesh.boundaries.contains(motions_[m].boundary) &&
        !boundary_mesh.node_sets.contains(motions_[m].boundary))
      throw InputError("explicit dynamics: the body has no boundary '" + motions_[m].boundary + "'");
    for (const Index node : boundary_mesh.boundary_nodes(motions_[m].boundary)) {
      const Vec<dim>& X = boundary_mesh.nodes[static_cast<std::size_t>(node)];
      approximation.evaluate(X, {}, shapes);
      for (int k = 0; k < dim; ++k) {
        if (!motions_[m].mask.on[static_cast<std::size_t>(k)] || !taken.insert({node, k}).second) continue;
        const auto row = static_cast<Index>(rows_.size());
        rows_.push_back({m, k, X});
        for (int a = 0; a < shapes.size(); ++a)
          entries.emplace_back(row, dofs.dof(shapes.ids[static_cast<std::size_t>(a)], k),
                               shapes.values[static_cast<std::size_t>(a)]);
      }
    }
  }
  C_.resize(static_cast<Index>(rows_.size()), n_);
  C_.setFromTriplets(entries.begin(), entries.end());
  if (!rows_.empty()) {
    const SparseMatrix S = C_ * inverse_mass_.asDiagonal() * C_.transpose();
    try {
      if (options_.constraint_solver)
        S_ = options_.constraint_solver(MatrixTraits{})->prepare_fixed_spd(S);  // SPD, no size: no guard
      else
        S_ = std::make_unique<SpdFactorisation>(S);
    } catch (const NumericalError& e) {
      throw InputError(std::string("explicit dynamics: the prescribed motions' constraints are dependent (") +
                       e.what() + ")");
    }
  }
  y_ = Vector::Zero(2 * n_);
  u_ = Vector::Zero(n_);
  v_ = Vector::Zero(n_);
  residual_ = Vector::Zero(n_);
  tool_residual_ = Vector::Zero(n_);
  constraint_force_ = Vector::Zero(n_);
  reactions_.assign(motions_.size(), Vec<dim>::Zero());
  forces_now_.assign(motions_.size() + terms_.size(), Vec<dim>::Zero());
  reported_ = forces_now_;
  ExplicitOptions integrator = options_.integrator;
  integrator_ =
      make_explicit_integrator(*this, std::span<double>(y_.data(), static_cast<std::size_t>(2 * n_)), 0.0, integrator);
  set_velocity(Vector::Zero(n_));
}

template <int dim>
ExplicitSolidSolver<dim>::~ExplicitSolidSolver() = default;

template <int dim>
void ExplicitSolidSolver<dim>::motion_values(double t, Vector& g, Vector* rate, Vector* acceleration) const {
  // The rates by central differences in load time (exact for motions quadratic in time), per
  // physical second.
  const double delta = 1e-4, T = options_.seconds_per_load_time;
  const auto n = static_cast<Index>(rows_.size());
  g.resize(n);
  if (rate) rate->resize(n);
  if (acceleration) acceleration->resize(n);
  for (Index r = 0; r < n; ++r) {
    const Row& row = rows_[static_cast<std::size_t>(r)];
    const auto& value = motions_[row.motion].value;
    const double g0 = value(row.X, t)[row.component];
    g[r] = g0;
    if (!rate && !acceleration) continue;
    const double gp = value(row.X, t + delta)[row.component], gm = value(row.X, t - delta)[row.component];
    if (rate) (*rate)[r] = (gp - gm) / (2.0 * delta * T);
    if (acceleration) (*acceleration)[r] = (gp - 2.0 * g0 + gm) / (delta * delta * T * T);
  }
}

template <int dim>
void ExplicitSolidSolver<dim>::forces(double tau, const double* y, double* a) {
  const double t = tau / options_.seconds_per_load_time;
  for (FreeTool& tool : free_tools_) {  // the leapfrog's drift of the tool: X + Δτ V + ½ Δτ² A
    const double h = tau - time_ * options_.seconds_per_load_time;
    FreeToolMotion<dim>& s = *tool.state;
    s.evaluated = s.displacement + h * s.velocity + (0.5 * h * h) * s.acceleration;
  }
  work_u_ = Eigen::Map<const Vector>(y, n_);
  residual_.setZero(n_);
  tool_residual_.setZero(n_);
  const std::size_t n_motions = motions_.size();
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    Vector& target = terms_[i].label == "contact" ? tool_residual_ : residual_;
    const Vec<dim> before = component_sums(target);
    assembler_->add(*terms_[i].scheme, *terms_[i].integrand, nullptr, &target, work_u_, &states_[i], t);
    forces_now_[n_motions + i] = before - component_sums(target);  // −Σ_a r_a
    if (report_)
      (terms_[i].label == "contact" ? report_->contact_seconds : report_->assembly_seconds) += seconds_since(t0);
  }
  for (FreeTool& tool : free_tools_) tool.acceleration_now = -forces_now_[n_motions + tool.term] / tool.state->mass;
  if (!residual_.allFinite() || !tool_residual_.allFinite())
    throw NumericalError("explicit dynamics at load time " + std::to_string(t) +
                         ": a point's deformation gradient has J <= 0 (or the residual is not finite)");
  const Eigen::Map<const Vector> v(y + n_, n_);
  Eigen::Map<Vector> acc(a, n_);
  acc = (-residual_ - tool_residual_ - options_.damping * mass_.cwiseProduct(v)).cwiseProduct(inverse_mass_);
  for (std::size_t m = 0; m < n_motions; ++m) forces_now_[m].setZero();
  if (!S_) return;
  const auto t0 = std::chrono::steady_clock::now();
  motion_values(t, g_, nullptr, &g_acceleration_);
  S_->solve(C_ * acc - g_acceleration_, lambda_);  // from the last λ (an iterative solve's guess)
  constraint_force_ = -(C_.transpose() * lambda_);
  acc += constraint_force_.cwiseProduct(inverse_mass_);
  for (std::size_t r = 0; r < rows_.size(); ++r)
    forces_now_[rows_[r].motion][rows_[r].component] -= lambda_[static_cast<Index>(r)];
  if (report_) report_->constraint_seconds += seconds_since(t0);
}

template <int dim>
void ExplicitSolidSolver<dim>::rhs(double tau, const double* y, double* ydot) {
  std::copy(y + n_, y + 2 * n_, ydot);
  forces(tau, y, ydot + n_);
}

template <int dim>
double ExplicitSolidSolver<dim>::stable_step(double tau, const double* /*y*/) {
  const double bound = stable_ > 0.0 ? stable_ : stable_step();
  // Equal steps to the end of the advance: a leapfrog whose steps alternate between the bound
  // and a sliver that lands on the target is unstable below the bound (measured on the struck
  // column: parametric growth from a 3 : 3 : 1 pattern at 0.85 of the critical step).
  const double remaining = target_ - tau;
  if (!(remaining > 0.0)) return bound;
  return remaining / std::ceil(remaining / bound * (1.0 - 1e-12));
}

template <int dim>
double ExplicitSolidSolver<dim>::stable_step() {
  SparseMatrix K = assembler_->make_matrix();
  Vector r = Vector::Zero(n_);
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    assembler_->add(*terms_[i].scheme, *terms_[i].integrand, &K, &r, u_, &states_[i], time_);
    states_[i].revert();
  }
  Vector row_sums = Vector::Zero(n_);
  for (Index j = 0; j < K.outerSize(); ++j)
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) row_sums[it.row()] += std::abs(it.value());
  const double omega_squared = row_sums.cwiseProduct(inverse_mass_).maxCoeff();
  // Nothing stiff left (every cell eroded, no contact): free flight, the last bound serves.
  if (omega_squared == 0.0 && energies_.eroded_elements > 0 && stable_ > 0.0) return stable_;
  if (!(omega_squared > 0.0) || !std::isfinite(omega_squared))
    throw NumericalError("explicit dynamics: the stiffness bound is " + std::to_string(omega_squared) +
                         " at load time " + std::to_string(time_));
  stable_ = options_.safety * 2.0 / std::sqrt(omega_squared);
  return stable_;
}

template <int dim>
void ExplicitSolidSolver<dim>::set_velocity(const Vector& v) {
  if (v.size() != n_) throw Error("ExplicitSolidSolver::set_velocity: wrong size");
  y_.tail(n_) = v;
  if (S_) {
    Vector rate;
    motion_values(time_, g_, &rate, nullptr);
    Vector correction;  // no guess: a different right-hand side from λ's
    S_->solve(rate - C_ * v, correction);
    y_.tail(n_) += inverse_mass_.cwiseProduct(C_.transpose() * correction);
  }
  v_ = y_.tail(n_);
  energies_.kinetic = kinetic_energy();
  restart_integration();
}

template <int dim>
void ExplicitSolidSolver<dim>::restart_integration() {
  const double tau = time_ * options_.seconds_per_load_time;
  integrator_->reset(tau);
  Vector a(n_);
  forces(tau, y_.data(), a.data());
  for (auto& s : states_) s.revert();
  accept_tool_accelerations();
  set_reported_forces(forces_now_);
}

template <int dim>
void ExplicitSolidSolver<dim>::accept_tool_accelerations() {
  for (FreeTool& tool : free_tools_) tool.state->acceleration = tool.acceleration_now;
}

template <int dim>
double ExplicitSolidSolver<dim>::kinetic_energy() const {
  double kinetic = 0.5 * v_.dot(mass_.cwiseProduct(v_));
  for (const FreeTool& tool : free_tools_) kinetic += 0.5 * tool.state->mass * tool.state->velocity.squaredNorm();
  return kinetic;
}

template <int dim>
void ExplicitSolidSolver<dim>::set_free_tool(std::size_t term, std::shared_ptr<FreeToolMotion<dim>> tool) {
  if (options_.integrator.method != ExplicitMethod::Leapfrog)
    throw InputError("explicit dynamics: a free tool needs the leapfrog integrator");
  if (term >= terms_.size()) throw Error("ExplicitSolidSolver::set_free_tool: no term " + std::to_string(term));
  if (!tool || !(tool->mass > 0.0)) throw InputError("explicit dynamics: a free tool's mass must be positive");
  tool->evaluated = tool->displacement;
  energies_.external += 0.5 * tool->mass * tool->velocity.squaredNorm();  // the launch
  free_tools_.push_back({term, std::move(tool), Vec<dim>::Zero()});
  energies_.kinetic = kinetic_energy();
  restart_integration();
}

template <int dim>
void ExplicitSolidSolver<dim>::set_u(const Vector& u, double t) {
  if (u.size() != n_) throw Error("ExplicitSolidSolver::set_u: wrong size");
  u_ = u, time_ = t;
  y_.head(n_) = u;
  set_velocity(v_.size() == n_ ? Vector(v_) : Vector(Vector::Zero(n_)));
}

template <int dim>
void ExplicitSolidSolver<dim>::set_energies(const ExplicitEnergies& e) {
  const double kinetic = energies_.kinetic;
  energies_ = e;
  energies_.kinetic = kinetic;
}

template <int dim>
SolverSnapshot ExplicitSolidSolver<dim>::snapshot() const {
  SolverSnapshot s;
  s.u = u_, s.time = time_, s.velocity = v_;
  s.scalars = {stable_,           static_cast<double>(steps_since_stable_),
               energies_.kinetic, energies_.internal,
               energies_.damping, energies_.external};
  for (const FreeTool& tool : free_tools_)
    for (const Vec<dim>* v : {&tool.state->displacement, &tool.state->velocity, &tool.state->acceleration})
      s.scalars.insert(s.scalars.end(), v->data(), v->data() + dim);
  for (const auto& state : states_) s.committed.push_back(state.committed_values());
  // The last evaluation (from the step's history, not the committed one: a return map from the
  // committed state at the same F rounds differently) and the integrator's cached rate.
  s.evaluation.assign(residual_.begin(), residual_.end());
  s.evaluation.insert(s.evaluation.end(), tool_residual_.begin(), tool_residual_.end());
  s.evaluation.insert(s.evaluation.end(), constraint_force_.begin(), constraint_force_.end());
  s.evaluation.insert(s.evaluation.end(), lambda_.begin(), lambda_.end());
  for (const Vec<dim>& f : forces_now_) s.evaluation.insert(s.evaluation.end(), f.data(), f.data() + dim);
  const std::vector<double> rate = integrator_->saved_rate();
  s.evaluation.insert(s.evaluation.end(), rate.begin(), rate.end());
  return s;
}

template <int dim>
void ExplicitSolidSolver<dim>::restore(const SolverSnapshot& s) {
  const std::size_t n_scalars = 6 + 3 * dim * free_tools_.size();
  if (s.u.size() != n_ || s.velocity.size() != n_ || s.scalars.size() != n_scalars ||
      s.committed.size() != states_.size())
    throw InputError("restart: the saved state does not fit this discretisation (or is not an explicit run's)");
  for (std::size_t k = 0; k < states_.size(); ++k) {
    if (s.committed[k].size() != states_[k].committed_values().size())
      throw InputError("restart: the saved history does not fit this discretisation");
    states_[k].committed_values() = s.committed[k];
    states_[k].revert();
  }
  u_ = s.u, v_ = s.velocity, time_ = s.time;
  y_.head(n_) = u_, y_.tail(n_) = v_;
  stable_ = s.scalars[0], steps_since_stable_ = static_cast<long>(s.scalars[1]);
  energies_ = {s.scalars[2], s.scalars[3], s.scalars[4], s.scalars[5]};
  count_eroded();
  const double* tool_values = s.scalars.data() + 6;
  for (FreeTool& tool : free_tools_) {
    for (Vec<dim>* v : {&tool.state->displacement, &tool.state->velocity, &tool.state->acceleration}) {
      *v = Eigen::Map<const Vec<dim>>(tool_values);
      tool_values += dim;
    }
    tool.state->evaluated = tool.state->displacement;
  }
  restart_integration();
  const auto n_rows = static_cast<Index>(rows_.size());
  const std::size_t n_forces = forces_now_.size() * dim;
  const auto size = static_cast<std::size_t>(3 * n_ + n_rows) + n_forces;
  if (s.evaluation.size() != size && s.evaluation.size() != size + static_cast<std::size_t>(2 * n_))
    throw InputError("restart: the saved evaluation does not fit this discretisation");
  residual_ = Eigen::Map<const Vector>(s.evaluation.data(), n_);
  tool_residual_ = Eigen::Map<const Vector>(s.evaluation.data() + n_, n_);
  constraint_force_ = Eigen::Map<const Vector>(s.evaluation.data() + 2 * n_, n_);
  lambda_ = Eigen::Map<const Vector>(s.evaluation.data() + 3 * n_, n_rows);
  const double* forces = s.evaluation.data() + 3 * n_ + n_rows;
  for (std::size_t j = 0; j < forces_now_.size(); ++j) forces_now_[j] = Eigen::Map<const Vec<dim>>(forces + j * dim);
  set_reported_forces(forces_now_);
  if (s.evaluation.size() > size) integrator_->restore_rate(std::span<const double>(s.evaluation).subspan(size));
}

template <int dim>
LoadStepReport ExplicitSolidSolver<dim>::run_steps(const StepControl& control, const StepCallback& on_step) {
  LoadStepReport out;
  out.time_reached = time_;
  const double end = control.end_time, eps = 1e-12 * std::max(1.0, std::abs(end));
  while (time_ < end - eps) {
    const double start = time_, t = next_load_time(time_, control.max_step, control);
    ExplicitReport r;
    try {
      r = advance(t);
    } catch (const NumericalError& e) {
      out.failure = "t = " + std::to_string(t) + ": " + e.what();
      out.time_reached = time_;
      return out;
    }
    StepRecord record;
    record.step = ++out.steps;
    record.time = time_;
    record.step_size = time_ - start;
    record.next_step = control.max_step;
    record.newton.converged = true;
    record.newton.iterations = static_cast<int>(r.steps);
    record.newton.assembly_seconds = r.assembly_seconds;
    record.newton.contact_seconds = r.contact_seconds;
    record.newton.solve_seconds = r.constraint_seconds;
    record.newton.bc_seconds = r.stable_step_seconds;
    out.iterations += record.newton.iterations;
    out.time_reached = time_;
    if (on_step && !on_step(record) && time_ < end - eps) {
      out.stopped = true;
      return out;
    }
  }
  out.completed = true;
  return out;
}

template <int dim>
Vec<dim> ExplicitSolidSolver<dim>::term_force(std::size_t term) {
  return reported_[motions_.size() + term];
}

template <int dim>
void ExplicitSolidSolver<dim>::set_reported_forces(const std::vector<Vec<dim>>& forces) {
  reported_ = forces;
  std::copy(forces.begin(), forces.begin() + static_cast<std::ptrdiff_t>(motions_.size()), reactions_.begin());
}

template <int dim>
bool ExplicitSolidSolver<dim>::erode_cells() {
  const ErosionRule& rule = options_.erosion;
  bool any = false;
  std::vector<QuadraturePoint<dim>> points;
  for (const ErodingTerm& e : eroding_) {
    QuadratureState& state = states_[e.term];
    const auto ns = static_cast<std::size_t>(state.n_values());
    std::vector<double>& committed = state.committed_values();
    for (Index c = 0; c < state.n_cells(); ++c) {
      const Index n = state.n_points(c), first = state.first_point(c);
      if (n == 0 || e.solid->eroded(state.committed_point(first))) continue;
      Index reached = 0;
      for (Index q = first; q < first + n; ++q) {
        const std::span<const double> point = state.committed_point(q);
        const double value = e.field < 0 ? e.solid->principal_strain(point) : point[static_cast<std::size_t>(e.field)];
        if (value >= rule.threshold) ++reached;
      }
      if (rule.all_points ? reached < n : reached == 0) continue;
      terms_[e.term].scheme->cell_points(c, points);
      const std::span<double> trial = state.trial(c);
      for (Index q = 0; q < n; ++q) {
        const std::span<double> point(committed.data() + static_cast<std::size_t>(first + q) * ns, ns);
        const auto& p = points[static_cast<std::size_t>(q)];
        energies_.erosion += p.JxW * measure_factor(model_, p.x[0]) * e.solid->work_density(point);
        e.solid->erode(point);
        e.solid->erode(trial.subspan(static_cast<std::size_t>(q) * ns, ns));
      }
      ++energies_.eroded_elements;
      any = true;
    }
  }
  return any;
}

template <int dim>
void ExplicitSolidSolver<dim>::count_eroded() {
  energies_.eroded_elements = 0, energies_.erosion = 0.0;
  std::vector<QuadraturePoint<dim>> points;
  for (const ErodingTerm& e : eroding_) {
    const QuadratureState& state = states_[e.term];
    for (Index c = 0; c < state.n_cells(); ++c) {
      const Index n = state.n_points(c), first = state.first_point(c);
      if (n == 0 || !e.solid->eroded(state.committed_point(first))) continue;
      terms_[e.term].scheme->cell_points(c, points);
      for (Index q = 0; q < n; ++q) {
        const auto& p = points[static_cast<std::size_t>(q)];
        energies_.erosion +=
            p.JxW * measure_factor(model_, p.x[0]) * e.solid->work_density(state.committed_point(first + q));
      }
      ++energies_.eroded_elements;
    }
  }
}

template <int dim>
Vec<dim> ExplicitSolidSolver<dim>::component_sums(const Vector& v) const {
  Vec<dim> sums = Vec<dim>::Zero();
  for (Index i = 0; i < v.size(); ++i) sums[i % dim] += v[i];
  return sums;
}

template <int dim>
ExplicitReport ExplicitSolidSolver<dim>::advance(double t) {
  ExplicitReport report;
  report_ = &report;
  const double T = options_.seconds_per_load_time, tau_end = t * T;
  target_ = tau_end;
  const ExplicitStats before = integrator_->stats();
  const bool leapfrog = options_.integrator.method == ExplicitMethod::Leapfrog;
  Vector r_old, f_old, d_old, scratch(n_);
  std::vector<Vec<dim>> impulse(forces_now_.size(), Vec<dim>::Zero()), moment = impulse, forces_old;
  const double tau_start = time_ * T, tau_mid = 0.5 * (tau_start + tau_end);
  try {
    while (time_ * T < tau_end - 1e-12 * std::max(1.0, std::abs(tau_end))) {
      if (stable_ <= 0.0 || steps_since_stable_ >= options_.stable_step_every) {
        const auto t0 = std::chrono::steady_clock::now();
        (void)stable_step();
        steps_since_stable_ = 0;
        report.stable_step_seconds += seconds_since(t0);
      }
      r_old = residual_, f_old = constraint_force_ - tool_residual_;
      forces_old = forces_now_;
      const double tau_old = time_ * T;
      d_old = options_.damping * mass_.cwiseProduct(v_);
      const double tau = integrator_->step(tau_end);
      // The histories and forces at the step's final state: the leapfrog's one evaluation is
      // there; an ERK method's last stage is not.
      if (!leapfrog) forces(tau, y_.data(), scratch.data());
      for (auto& s : states_) s.commit();
      const Vector du = y_.head(n_) - u_;
      u_ = y_.head(n_), v_ = y_.tail(n_);
      time_ = tau >= tau_end ? t : tau / T;
      ++steps_since_stable_, ++report.steps;
      energies_.internal += 0.5 * (r_old + residual_).dot(du);
      energies_.external += 0.5 * (f_old + constraint_force_ - tool_residual_).dot(du);
      energies_.damping += 0.5 * (d_old + options_.damping * mass_.cwiseProduct(v_)).dot(du);
      for (FreeTool& tool : free_tools_) {  // the tool's closing kick, and the contact work on it
        FreeToolMotion<dim>& s = *tool.state;
        const std::size_t j = motions_.size() + tool.term;
        energies_.external -= 0.5 * (forces_old[j] + forces_now_[j]).dot(s.evaluated - s.displacement);
        s.velocity += (0.5 * (tau - tau_old)) * (s.acceleration + tool.acceleration_now);
        s.displacement = s.evaluated;
        s.acceleration = tool.acceleration_now;
      }
      energies_.kinetic = kinetic_energy();
      if (!eroding_.empty() && erode_cells()) {  // the next step starts from the eroded state
        integrator_->reset(tau);
        forces(tau, y_.data(), scratch.data());
        for (auto& s : states_) s.revert();
        accept_tool_accelerations();
      }
      for (std::size_t j = 0; j < impulse.size(); ++j) {
        const double h = 0.5 * (tau - tau_old);
        impulse[j] += h * (forces_old[j] + forces_now_[j]);
        moment[j] += h * ((tau_old - tau_mid) * forces_old[j] + (tau - tau_mid) * forces_now_[j]);
      }
    }
  } catch (...) {
    report_ = nullptr;
    for (auto& s : states_) s.revert();
    y_.head(n_) = u_, y_.tail(n_) = v_;  // the last completed step
    integrator_->reset(time_ * T);
    throw;
  }
  // The reported forces: the end value of the least-squares line through each force over this
  // advance, F = M0/Δ + 6 M1/Δ² with M0 = ∫F dτ and M1 = ∫F (τ − τ_mid) dτ (exact for a linear
  // trend, so no lag of half the interval), which filters the ringing of explicit contact and
  // impact; the last values for an empty advance.
  if (const double span = time_ * T - tau_start; span > 0.0) {
    for (std::size_t j = 0; j < impulse.size(); ++j) impulse[j] = impulse[j] / span + (6.0 / (span * span)) * moment[j];
    set_reported_forces(impulse);
  } else {
    set_reported_forces(forces_now_);
  }
  const ExplicitStats after = integrator_->stats();
  report.rhs_evaluations = after.rhs_evaluations - before.rhs_evaluations;
  report.stable_step = stable_;
  report.last_step = after.last_step;
  report_ = nullptr;
  return report;
}

void check_explicit_step_count(double duration_s, double step_s, const std::string& duration_key,
                               const std::string& hint) {
  const double steps = duration_s / step_s;
  if (steps <= max_explicit_steps) return;
  char text[200];
  std::snprintf(text, sizeof text,
                " = %g s needs about %.3g explicit steps of %.3g s (the stable step at the start), more than %.0e; ",
                duration_s, steps, step_s, max_explicit_steps);
  throw InputError(duration_key + text + hint);
}

template class ExplicitSolidSolver<2>;
template class ExplicitSolidSolver<3>;

}  // namespace xefg
