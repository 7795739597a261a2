#include "framework/time/explicit_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <exception>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

namespace {

ExplicitMethod erk_table(const char* name, ARKODE_ERKTableID table, int order) {
  return ExplicitMethod{name, static_cast<int>(table), order, {}};
}

}  // namespace

const ExplicitMethod ExplicitMethod::HeunEuler = erk_table("heun_euler", ARKODE_HEUN_EULER_2_1_2, 2);
const ExplicitMethod ExplicitMethod::BogackiShampine = erk_table("bogacki_shampine", ARKODE_BOGACKI_SHAMPINE_4_2_3, 3);
const ExplicitMethod ExplicitMethod::Zonneveld = erk_table("zonneveld", ARKODE_ZONNEVELD_5_3_4, 4);
const ExplicitMethod ExplicitMethod::DormandPrince = erk_table("dormand_prince", ARKODE_DORMAND_PRINCE_7_4_5, 5);
const ExplicitMethod ExplicitMethod::Leapfrog{
    "leapfrog", -1, 2,
    [](ExplicitSystem& system, std::span<double> state, double t0,
       const ExplicitOptions& options) -> std::unique_ptr<ExplicitIntegrator> {
      return std::make_unique<xefg::Leapfrog>(system, state, t0, options.fixed_step);
    }};

const std::vector<ExplicitMethod>& builtin_explicit_methods() {
  static const std::vector<ExplicitMethod> methods{ExplicitMethod::HeunEuler, ExplicitMethod::BogackiShampine,
                                                   ExplicitMethod::Zonneveld, ExplicitMethod::DormandPrince,
                                                   ExplicitMethod::Leapfrog};
  return methods;
}

const ExplicitMethod& parse_explicit_method(const std::string& name) {
  for (const ExplicitMethod& m : builtin_explicit_methods())
    if (m.name == name) return m;
  throw InputError(unknown_name_message("explicit method", name, explicit_method_names()));
}

std::string to_string(const ExplicitMethod& method) {
  return method.name;
}

std::vector<std::string> explicit_method_names() {
  std::vector<std::string> names;
  for (const ExplicitMethod& m : builtin_explicit_methods()) names.push_back(m.name);
  return names;
}

struct ArkodeExplicit::Impl {
  ExplicitSystem* system = nullptr;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  void* memory = nullptr;
  std::exception_ptr error;                    ///< a throw inside a callback, rethrown after ARKODE returns
  static constexpr double cfl_fraction = 0.5;  ///< ARKODE's default; must lie in (0, 1)

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      self->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;  // unrecoverable
    }
  }
  static int stability(N_Vector y, realtype t, realtype* h_stab, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      // ARKODE takes cfl_fraction · h_stab (a fraction below 1): undo it, the system's bound is the bound.
      *h_stab = self->system->stable_step(t, N_VGetArrayPointer(y)) / cfl_fraction;
      return 0;
    } catch (...) {
      self->error = std::current_exception();
      return -1;
    }
  }
  void check(int flag, const char* call) const {
    if (flag < 0) {
      if (error) std::rethrow_exception(error);
      char* name = ERKStepGetReturnFlagName(flag);  // allocated by SUNDIALS
      const std::string reason = name != nullptr ? name : std::to_string(flag);
      std::free(name);
      throw NumericalError(std::string("ARKODE ") + call + " failed: " + reason);
    }
  }
  ~Impl() {
    if (memory) ERKStepFree(&memory);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

ArkodeExplicit::ArkodeExplicit(ExplicitSystem& system, std::span<double> state, double t0,
                               const ExplicitOptions& options)
    : impl_(std::make_unique<Impl>()) {
  t_ = t0;
  if (options.method.arkode_table < 0)
    throw Error("ArkodeExplicit: '" + options.method.name + "' is not an ARKODE table");
  Impl& m = *impl_;
  m.system = &system;
  const auto n = static_cast<sunindextype>(state.size());
  if (SUNContext_Create(nullptr, &m.context) != 0) throw Error("SUNDIALS: cannot create a context");
  m.y = N_VMake_Serial(n, state.data(), m.context);  // wraps the caller's array
  m.memory = ERKStepCreate(&Impl::rhs, t0, m.y, m.context);
  if (m.memory == nullptr) throw Error("ARKODE: ERKStepCreate failed");
  m.check(ERKStepSetUserData(m.memory, &m), "SetUserData");
  m.check(ERKStepSetTableNum(m.memory, static_cast<ARKODE_ERKTableID>(options.method.arkode_table)), "SetTableNum");
  if (options.atol.size() == state.size()) {
    m.atol = N_VNew_Serial(n, m.context);
    std::copy(options.atol.begin(), options.atol.end(), N_VGetArrayPointer(m.atol));
    m.check(ERKStepSVtolerances(m.memory, options.rtol, m.atol), "SVtolerances");
  } else {
    const double a = options.atol.empty() ? 1e-8 : options.atol.front();
    m.check(ERKStepSStolerances(m.memory, options.rtol, a), "SStolerances");
  }
  m.check(ERKStepSetStabilityFn(m.memory, &Impl::stability, &m), "SetStabilityFn");
  m.check(ERKStepSetCFLFraction(m.memory, Impl::cfl_fraction), "SetCFLFraction");
  m.check(ERKStepSetMaxNumSteps(m.memory, 0), "SetMaxNumSteps");
  if (options.initial_step > 0.0) m.check(ERKStepSetInitStep(m.memory, options.initial_step), "SetInitStep");
  if (options.max_step > 0.0) m.check(ERKStepSetMaxStep(m.memory, options.max_step), "SetMaxStep");
  if (options.fixed_step > 0.0) m.check(ERKStepSetFixedStep(m.memory, options.fixed_step), "SetFixedStep");
}

ArkodeExplicit::~ArkodeExplicit() = default;

double ArkodeExplicit::step(double t_stop) {
  Impl& m = *impl_;
  m.check(ERKStepSetStopTime(m.memory, t_stop), "SetStopTime");
  realtype t = t_;
  const int flag = ERKStepEvolve(m.memory, t_stop, m.y, &t, ARK_ONE_STEP);
  m.check(flag, "Evolve");
  t_ = t;
  return t_;
}

void ArkodeExplicit::reset(double t) {
  impl_->check(ERKStepReset(impl_->memory, t, impl_->y), "Reset");
  t_ = t;
}

std::unique_ptr<ExplicitIntegrator> make_explicit_integrator(ExplicitSystem& system, std::span<double> state, double t0,
                                                             const ExplicitOptions& options) {
  if (options.method.stepper) return options.method.stepper(system, state, t0, options);
  return std::make_unique<ArkodeExplicit>(system, state, t0, options);
}

Leapfrog::Leapfrog(ExplicitSystem& system, std::span<double> state, double t0, double fixed_step)
    : system_(system), y_(state), rate_(state.size()), predicted_(state.size()), fixed_step_(fixed_step) {
  t_ = t0;
  const std::size_t n = system.n_positions();
  if (n == 0 || 2 * n > state.size())
    throw Error("leapfrog: the system has no position/velocity split (n_positions); use an ARKODE method");
}

void Leapfrog::reset(double t) {
  t_ = t;
  rate_current_ = false;
}

double Leapfrog::step(double t_stop) {
  const std::size_t n_x = system_.n_positions(), size = y_.size();
  if (!rate_current_) {
    system_.rhs(t_, y_.data(), rate_.data());
    ++stats_.rhs_evaluations;
    rate_current_ = true;
  }
  const double stable = fixed_step_ > 0.0 ? fixed_step_ : system_.stable_step(t_, y_.data());
  if (!(stable > 0.0) || !std::isfinite(stable))
    throw NumericalError("leapfrog: the stable step is " + std::to_string(stable) + " at t = " + std::to_string(t_));
  const double dt = std::min(stable, t_stop - t_), half = 0.5 * dt;
  const double t_new = t_stop - t_ <= stable ? t_stop : t_ + dt;      // exactly t_stop on the last step
  for (std::size_t k = n_x; k < size; ++k) y_[k] += half * rate_[k];  // kick
  for (std::size_t k = 0; k < n_x; ++k) y_[k] += dt * y_[n_x + k];    // drift with v at the half step
  std::copy(y_.begin(), y_.begin() + static_cast<std::ptrdiff_t>(n_x), predicted_.begin());
  for (std::size_t k = n_x; k < size; ++k) predicted_[k] = y_[k] + half * rate_[k];
  system_.rhs(t_new, predicted_.data(), rate_.data());
  ++stats_.rhs_evaluations;
  for (std::size_t k = n_x; k < size; ++k) y_[k] += half * rate_[k];  // kick
  t_ = t_new;
  ++stats_.steps;
  ++stats_.stability_limited;
  stats_.last_step = dt;
  return t_;
}

std::vector<double> Leapfrog::saved_rate() const {
  return rate_current_ ? rate_ : std::vector<double>{};
}

void Leapfrog::restore_rate(std::span<const double> rate) {
  if (rate.size() != rate_.size()) throw Error("leapfrog: the saved rate does not fit the state");
  std::copy(rate.begin(), rate.end(), rate_.begin());
  rate_current_ = true;
}

ExplicitStats ArkodeExplicit::stats() const {
  ExplicitStats s;
  void* mem = impl_->memory;
  ERKStepGetNumSteps(mem, &s.steps);
  ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations);
  ERKStepGetNumExpSteps(mem, &s.stability_limited);
  ERKStepGetNumAccSteps(mem, &s.accuracy_limited);
  ERKStepGetNumErrTestFails(mem, &s.error_test_failures);
  ERKStepGetLastStep(mem, &s.last_step);
  ERKStepGetCurrentStep(mem, &s.next_step);
  return s;
}

}  // namespace xefg
