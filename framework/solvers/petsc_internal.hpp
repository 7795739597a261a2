// What the PETSc translation units share (petsc_solver.cpp, the serial solver, and
// petsc_distributed.cpp, the distributed one): error checks, owning handles, a solver's own
// options under its prefix, and the Krylov method's configuration. Internal: it includes
// PETSc's headers, so it is not installed (cmake/XefgPackage.cmake excludes it).
#pragma once

#include <petscksp.h>

#include <chrono>
#include <string>
#include <vector>

#include "framework/core/timer.hpp"
#include "framework/solvers/linear_solver.hpp"
#include "framework/solvers/petsc_solver.hpp"

namespace xefg::petsc {

/// Throws NumericalError naming the PETSc call when code is not 0.
void check(PetscErrorCode code, const char* call);

/// Owns one PETSc object and destroys it (Mat, Vec, KSP, MatNullSpace, VecScatter).
template <class T, PetscErrorCode (*destroy)(T*)>
class Owned {
 public:
  Owned() = default;
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() { reset(); }
  void reset() {
    if (object != nullptr) destroy(&object);
    object = nullptr;
  }
  T object = nullptr;
};
using OwnedMat = Owned<::Mat, MatDestroy>;
using OwnedVec = Owned<::Vec, VecDestroy>;
using OwnedKsp = Owned<KSP, KSPDestroy>;
using OwnedNullSpace = Owned<MatNullSpace, MatNullSpaceDestroy>;

/// An InputError for the key (through options.refuse when set, which names the scene's file and
/// line).
[[noreturn]] void refuse(const PetscSolverOptions& options, const std::string& key, const std::string& why);

/// A solver's options string in PETSc's options database under the solver's own prefix (stem
/// and a process-wide counter: "xefg3_"), so two solvers never share an option: "-pc_gamg_threshold
/// 0.05" is inserted as "-xefg3_pc_gamg_threshold 0.05" (a '-' followed by a digit or '.' is a
/// negative value). Removed again by the destructor. A token that is neither a name nor a value
/// after one is an InputError at "options".
class PrefixedOptions {
 public:
  PrefixedOptions(const std::string& stem, const PetscSolverOptions& options);
  PrefixedOptions(const PrefixedOptions&) = delete;
  PrefixedOptions& operator=(const PrefixedOptions&) = delete;
  ~PrefixedOptions();
  [[nodiscard]] const std::string& prefix() const { return prefix_; }
  /// Options of this solver that PETSc never read are misspelt or belong to another method: an
  /// InputError at "options" naming them (PETSc itself would only warn at exit, -options_left).
  /// `user` says what read them (default: the KSP and PC of options).
  void refuse_unused(const PetscSolverOptions& options, const std::string& user = "") const;

 private:
  std::string prefix_;
  std::vector<std::string> inserted_;
};

/// The KSP of operator A as the options say: Krylov method, preconditioner, tolerances, the
/// preconditioning side and norm, and the options prefix; the caller adds its own settings and
/// then calls KSPSetFromOptions.
void configure_ksp(KSP ksp, ::Mat A, const PetscSolverOptions& options, const std::string& prefix);

/// What a Krylov method's negative reason means for the user (a sentence, or "").
std::string reason_hint(KSPConvergedReason reason);

/// The NumericalError text of a Krylov solve that stopped with a negative reason: the method,
/// KSP's reason, the iterations, the residual and what to do about it.
std::string divergence_message(const std::string& what, const IterativeSolveReport& report, KSPConvergedReason reason);

}  // namespace xefg::petsc
