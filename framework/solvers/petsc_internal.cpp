#include "framework/solvers/petsc_internal.hpp"

#include <atomic>
#include <cctype>
#include <sstream>

#include "framework/core/error.hpp"

namespace xefg::petsc {

void check(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw NumericalError(std::string("PETSc: ") + call + " failed (" + (text != nullptr ? text : "error") + ", code " +
                       std::to_string(static_cast<int>(code)) + ")");
}

void refuse(const PetscSolverOptions& options, const std::string& key, const std::string& why) {
  if (options.refuse) options.refuse(key, why);
  throw InputError("key '" + key + "': " + why);
}

namespace {
std::atomic<int> next_prefix{0};
}  // namespace

PrefixedOptions::PrefixedOptions(const std::string& stem, const PetscSolverOptions& options)
    : prefix_(stem + std::to_string(next_prefix++) + "_") {
  std::istringstream tokens(options.options);
  std::string token, rewritten;
  while (tokens >> token) {
    const bool is_name = token.size() > 1 && token[0] == '-' &&
                         std::isdigit(static_cast<unsigned char>(token[1])) == 0 && token[1] != '.';
    if (is_name) {
      if (std::isalpha(static_cast<unsigned char>(token[1])) == 0)
        refuse(options, "options", "'" + token + "' is not a PETSc option name (-name [value] ...)");
      inserted_.push_back(token.substr(1));
      token = "-" + prefix_ + token.substr(1);
    } else if (rewritten.empty()) {
      refuse(options, "options", "'" + token + "' is a value before any option name (-name [value] ...)");
    }
    rewritten += (rewritten.empty() ? "" : " ") + token;
  }
  if (!rewritten.empty()) check(PetscOptionsInsertString(nullptr, rewritten.c_str()), "PetscOptionsInsertString");
}

PrefixedOptions::~PrefixedOptions() {
  for (const std::string& name : inserted_) PetscOptionsClearValue(nullptr, ("-" + prefix_ + name).c_str());
}

void PrefixedOptions::refuse_unused(const PetscSolverOptions& options, const std::string& user) const {
  PetscInt n = 0;
  char** names = nullptr;
  char** values = nullptr;
  check(PetscOptionsLeftGet(nullptr, &n, &names, &values), "PetscOptionsLeftGet");
  std::string unused;
  for (PetscInt i = 0; i < n; ++i) {
    std::string name = names[i];
    if (!name.empty() && name[0] == '-') name.erase(0, 1);
    if (name.rfind(prefix_, 0) == 0) unused += (unused.empty() ? "-" : ", -") + name.substr(prefix_.size());
  }
  PetscOptionsLeftRestore(nullptr, &n, &names, &values);
  if (!unused.empty())
    refuse(options, "options",
           "PETSc did not use the option(s) " + unused + " with " +
               (user.empty() ? "ksp = '" + options.ksp + "', pc = '" + options.pc + "'" : user) +
               " (misspelt, or not an option of this method)");
}

void configure_ksp(KSP ksp, ::Mat A, const PetscSolverOptions& options, const std::string& prefix) {
  PC pc = nullptr;
  check(KSPSetOptionsPrefix(ksp, prefix.c_str()), "KSPSetOptionsPrefix");
  check(KSPSetOperators(ksp, A, A), "KSPSetOperators");
  check(KSPSetType(ksp, options.ksp.c_str()), "KSPSetType");
  check(KSPGetPC(ksp, &pc), "KSPGetPC");
  check(PCSetType(pc, options.pc.c_str()), "PCSetType");
  check(KSPSetTolerances(ksp, options.rtol, PETSC_DEFAULT, PETSC_DEFAULT, options.max_iterations), "KSPSetTolerances");
  if (options.right_preconditioning) check(KSPSetPCSide(ksp, PC_RIGHT), "KSPSetPCSide");
  if (options.unpreconditioned_norm) check(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
}

std::string reason_hint(KSPConvergedReason reason) {
  switch (reason) {
    case KSP_DIVERGED_ITS:
      return " Raise max_iterations, or use a stronger preconditioner or a direct solver.";
    case KSP_DIVERGED_INDEFINITE_PC:
    case KSP_DIVERGED_INDEFINITE_MAT:
      return " The system (or its preconditioner) is not positive definite: use a direct solver (umfpack).";
    case KSP_DIVERGED_BREAKDOWN:
    case KSP_DIVERGED_DTOL:
    case KSP_DIVERGED_NANORINF:
      return " The system is likely singular (rigid-body modes left free) or badly scaled.";
    default:
      return "";
  }
}

std::string divergence_message(const std::string& what, const IterativeSolveReport& report, KSPConvergedReason reason) {
  std::ostringstream message;
  message << what << " (" << report.ksp << " + " << report.pc << ") did not converge: " << KSPConvergedReasons[reason]
          << " after " << report.iterations << " iterations, relative residual " << report.final_relative_residual
          << " (" << report.norm << " norm; rtol " << report.rtol << ")." << reason_hint(reason);
  return message.str();
}

}  // namespace xefg::petsc
