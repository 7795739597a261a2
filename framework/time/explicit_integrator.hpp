// Explicit time integration of y' = f(t, y). The default is SUNDIALS ARKODE's ERKStep: the
// system supplies the right-hand side and its stable step (CFL-type limits), which ARKODE
// receives as its stability function, so each step is min(accuracy step, stable step). The
// state array is the caller's (an N_Vector wraps it: no copy per step); ARKODE writes each new
// solution into it. The alternative is a kick-drift-kick leapfrog for systems whose state opens
// with positions x and velocities v, dx/dt = v (Leapfrog below): one evaluation per step, no
// error control, symplectic when the forces do not depend on v. It exists because ERKStep's own
// work per step (error weights, norms, interpolation: about 20 ns per state entry measured on
// this machine, 1.4 ms of the dam break's 2.9 ms step) exceeds SPH's pair loop; the dam-break
// study in the issue note compares the two. Shared by SPH, the explicit solid dynamics and the
// explicit forming driver. The methods are registered (registries.explicit_integrators, filled
// by register_framework from builtin_explicit_methods()). SUNDIALS stays inside the .cpp.
#pragma once

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace xefg {

/// An ODE system for ArkodeExplicit. rhs and stable_step may throw; the integrator rethrows.
class ExplicitSystem {
 public:
  virtual ~ExplicitSystem() = default;
  /// ydot = f(t, y); y and ydot have the state's length.
  virtual void rhs(double t, const double* y, double* ydot) = 0;
  /// The largest stable step at (t, y) (the CFL, force and viscous limits), from the last
  /// evaluation of rhs.
  virtual double stable_step(double t, const double* y) = 0;
  /// For the leapfrog: the state opens with n_positions position entries followed by as many
  /// velocity entries, and d(position)/dt = velocity. 0: the system has no such split.
  [[nodiscard]] virtual std::size_t n_positions() const { return 0; }
};

class ExplicitIntegrator;
struct ExplicitOptions;

/// An explicit method as registered: an ERKStep Butcher table (its ARKODE table id and order),
/// or a stepper of its own (the leapfrog). Methods compare by name. The built-ins are also named
/// constants (ExplicitMethod::Leapfrog, ...), the entries of builtin_explicit_methods().
struct ExplicitMethod {
  using Stepper = std::function<std::unique_ptr<ExplicitIntegrator>(ExplicitSystem& system, std::span<double> state,
                                                                    double t0, const ExplicitOptions& options)>;
  std::string name;
  int arkode_table = -1;  ///< ARKODE_ERKTableID of the Butcher table; −1: `stepper` steps
  int order = 0;          ///< order of accuracy (of the embedded pair's solution for the tables)
  Stepper stepper;        ///< set when the method is not an ARKODE table
  bool operator==(const ExplicitMethod& other) const { return name == other.name; }

  static const ExplicitMethod HeunEuler, BogackiShampine, Zonneveld, DormandPrince, Leapfrog;
};

/// The built-in methods: ERKStep's heun_euler (2), bogacki_shampine (3), zonneveld (4),
/// dormand_prince (5), and the leapfrog (2).
const std::vector<ExplicitMethod>& builtin_explicit_methods();
/// A built-in method by name: InputError "unknown explicit method ...; did you mean ...?".
const ExplicitMethod& parse_explicit_method(const std::string& name);
std::string to_string(const ExplicitMethod& method);
/// The built-in names (sorted as registered).
std::vector<std::string> explicit_method_names();

struct ExplicitOptions {
  ExplicitMethod method = ExplicitMethod::HeunEuler;  ///< copied: its stepper travels with the options
  double rtol = 1e-3;
  std::vector<double> atol;   ///< per component (the state's length), or one value for all
  double initial_step = 0.0;  ///< 0: ARKODE's estimate (capped by the stable step)
  double max_step = 0.0;      ///< 0: none
  /// > 0: every step has this size (ARKODE: ERKStepSetFixedStep, no error control); the
  /// caller checks it against the stable step.
  double fixed_step = 0.0;
};

struct ExplicitStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long stability_limited = 0;  ///< steps whose size the stable step set
  long accuracy_limited = 0;   ///< steps whose size the error estimate set
  long error_test_failures = 0;
  double last_step = 0.0;
  double next_step = 0.0;  ///< the step the integrator plans next (ARKODE; 0 for the leapfrog)
};

/// A time stepper over the caller's state array.
class ExplicitIntegrator {
 public:
  virtual ~ExplicitIntegrator() = default;
  /// One step, never past t_stop; the state array then holds y(t). Returns t. Throws
  /// NumericalError naming the cause when the step fails.
  virtual double step(double t_stop) = 0;
  /// After the caller changed the state array between steps (reordering, a projection).
  virtual void reset(double t) = 0;
  [[nodiscard]] virtual ExplicitStats stats() const = 0;
  [[nodiscard]] double time() const { return t_; }
  /// The rate an integrator carries into its next step (the leapfrog's last evaluation; empty
  /// when it keeps none), and its restoration after reset() on the same state (a restart that
  /// continues bit for bit).
  [[nodiscard]] virtual std::vector<double> saved_rate() const { return {}; }
  virtual void restore_rate(std::span<const double> /*rate*/) {}

 protected:
  double t_ = 0.0;
};

/// The integrator of options.method (its stepper, or ArkodeExplicit for a table).
std::unique_ptr<ExplicitIntegrator> make_explicit_integrator(ExplicitSystem& system, std::span<double> state, double t0,
                                                             const ExplicitOptions& options);

class ArkodeExplicit final : public ExplicitIntegrator {
 public:
  ArkodeExplicit(ExplicitSystem& system, std::span<double> state, double t0, const ExplicitOptions& options);
  ~ArkodeExplicit() override;
  ArkodeExplicit(const ArkodeExplicit&) = delete;
  ArkodeExplicit& operator=(const ArkodeExplicit&) = delete;

  double step(double t_stop) override;
  void reset(double t) override;
  [[nodiscard]] ExplicitStats stats() const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Kick-drift-kick leapfrog (Verlet) with one evaluation per step, the step being the system's
/// stable step: with F = f(y) split into the position rate (= v) and the rest G,
///   w ← w + ½Δt G(yₙ);  x ← x + Δt v;  G(yₙ₊₁) at (x, w + ½Δt G(yₙ));  w ← w + ½Δt G(yₙ₊₁)
/// where w is every entry after the positions (velocities, density, energy, ...). The force
/// evaluation sees w predicted to the new time, so velocity-dependent terms (viscosity,
/// continuity) stay second order to within that prediction.
class Leapfrog final : public ExplicitIntegrator {
 public:
  Leapfrog(ExplicitSystem& system, std::span<double> state, double t0, double fixed_step = 0.0);
  double step(double t_stop) override;
  void reset(double t) override;
  [[nodiscard]] ExplicitStats stats() const override { return stats_; }
  [[nodiscard]] std::vector<double> saved_rate() const override;
  void restore_rate(std::span<const double> rate) override;

 private:
  ExplicitSystem& system_;
  std::span<double> y_;
  std::vector<double> rate_, predicted_;
  bool rate_current_ = false;
  double fixed_step_ = 0.0;
  ExplicitStats stats_;
};

}  // namespace xefg
