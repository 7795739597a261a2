// The one translation unit that includes PETSc and MPI (petsc_solver.hpp).
#include "framework/solvers/petsc_solver.hpp"

#include <petscksp.h>
// KSPList and PCList, the registered Krylov methods and preconditioners: only PETSc's private
// headers declare them, and "known: ..." in a refusal needs them.
#include <petsc/private/kspimpl.h>
#include <petsc/private/pcimpl.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {
namespace {

static_assert(std::is_same_v<PetscInt, Index> && std::is_same_v<PetscScalar, double>,
              "xefg's sparse matrices are copied as they are: PETSc must have 32-bit indices and real doubles");

void check(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw NumericalError(std::string("PETSc: ") + call + " failed (" + (text != nullptr ? text : "error") + ", code " +
                       std::to_string(static_cast<int>(code)) + ")");
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// PETSc's process-wide state (it has no other): initialised by the first solver made, with MPI
// when nobody started it, and finalised at exit (a function-local static, destroyed after main
// returns, when no solver is left). PETSc's signal handler stays off so that xefg's (and the
// sanitizers') stay in charge; errors return codes (check()) instead of printing.
class PetscSession {
 public:
  static void ensure() { static const PetscSession session; }
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;

 private:
  PetscSession() {
    PetscBool initialised = PETSC_FALSE;
    check(PetscInitialized(&initialised), "PetscInitialized");
    if (initialised == PETSC_TRUE) return;  // the embedding program's: it finalises
    static char program[] = "xefg", no_signals[] = "-no_signal_handler";
    static char* arguments[] = {program, no_signals, nullptr};
    int argc = 2;
    char** argv = arguments;
    check(PetscInitialize(&argc, &argv, nullptr, nullptr), "PetscInitialize");
    owner_ = true;
    check(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr), "PetscPushErrorHandler");
    check(KSPInitializePackage(), "KSPInitializePackage");
    check(PCInitializePackage(), "PCInitializePackage");
  }
  ~PetscSession() {
    if (owner_) PetscFinalize();
  }
  bool owner_ = false;
};

/// Owns one PETSc object and destroys it (Mat, Vec, KSP, MatNullSpace).
template <class T, PetscErrorCode (*destroy)(T*)>
class Owned {
 public:
  Owned() = default;
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (object != nullptr) destroy(&object);
  }
  T object = nullptr;
};
using OwnedMat = Owned<::Mat, MatDestroy>;
using OwnedVec = Owned<::Vec, VecDestroy>;
using OwnedKsp = Owned<KSP, KSPDestroy>;
using OwnedNullSpace = Owned<MatNullSpace, MatNullSpaceDestroy>;

std::vector<std::string> registered_names(PetscFunctionList list) {
  const char** names = nullptr;
  int n = 0;
  check(PetscFunctionListGet(list, &names, &n), "PetscFunctionListGet");
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    if (names[i] != nullptr) out.emplace_back(names[i]);
  PetscFree(names);
  std::sort(out.begin(), out.end());
  return out;
}

/// "" when PETSc has a type of that name in list, else "unknown ...; known: ...".
std::string type_refusal(const char* kind, PetscFunctionList list, const std::string& name) {
  const std::vector<std::string> known = registered_names(list);
  if (std::find(known.begin(), known.end(), name) != known.end()) return {};
  return unknown_name_message(kind, name, known);
}

/// A Vec holding a copy of v.
void copy_to_vec(const double* v, PetscInt n, OwnedVec& out) {
  check(VecCreateSeq(PETSC_COMM_SELF, n, &out.object), "VecCreateSeq");
  PetscScalar* a = nullptr;
  check(VecGetArray(out.object, &a), "VecGetArray");
  std::copy(v, v + n, a);
  check(VecRestoreArray(out.object, &a), "VecRestoreArray");
}

/// K as a sequential AIJ matrix, preallocated row by row. A symmetric K's CSC columns are its
/// rows (sorted, whole: MAT_SORTED_FULL); otherwise each column is inserted as a column.
void copy_to_aij(const SparseMatrix& K, bool symmetric, int block_size, OwnedMat& A) {
  const SparseMatrix compressed = K.isCompressed() ? SparseMatrix() : SparseMatrix(K);
  const SparseMatrix& M = K.isCompressed() ? K : compressed;
  const PetscInt n = M.rows();
  const Index* outer = M.outerIndexPtr();
  const Index* inner = M.innerIndexPtr();
  const double* values = M.valuePtr();
  std::vector<PetscInt> row_nonzeros(static_cast<std::size_t>(n), 0);
  if (symmetric) {
    for (PetscInt j = 0; j < n; ++j) row_nonzeros[static_cast<std::size_t>(j)] = outer[j + 1] - outer[j];
  } else {
    for (Index k = 0; k < outer[n]; ++k) ++row_nonzeros[static_cast<std::size_t>(inner[k])];
  }
  check(MatCreate(PETSC_COMM_SELF, &A.object), "MatCreate");
  check(MatSetSizes(A.object, n, n, n, n), "MatSetSizes");
  check(MatSetType(A.object, MATSEQAIJ), "MatSetType");
  if (block_size > 1 && n % block_size == 0) check(MatSetBlockSize(A.object, block_size), "MatSetBlockSize");
  check(MatSeqAIJSetPreallocation(A.object, 0, row_nonzeros.data()), "MatSeqAIJSetPreallocation");
  if (symmetric) check(MatSetOption(A.object, MAT_SORTED_FULL, PETSC_TRUE), "MatSetOption");
  for (PetscInt j = 0; j < n; ++j) {
    const PetscInt length = outer[j + 1] - outer[j];
    if (length == 0) continue;
    const PetscInt* rows = inner + outer[j];
    const double* column = values + outer[j];
    if (symmetric)
      check(MatSetValues(A.object, 1, &j, length, rows, column, INSERT_VALUES), "MatSetValues");
    else
      check(MatSetValues(A.object, length, rows, 1, &j, column, INSERT_VALUES), "MatSetValues");
  }
  check(MatAssemblyBegin(A.object, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(A.object, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

/// What a Krylov method's reason means for the user.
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

class PetscSolver final : public LinearSolver {
 public:
  explicit PetscSolver(PetscSolverOptions options)
      : options_(std::move(options)), prefix_("xefg" + std::to_string(next_prefix_++) + "_") {
    PetscSession::ensure();
    if (const std::string why = type_refusal("Krylov method (PETSc KSP type)", KSPList, options_.ksp); !why.empty())
      refuse("ksp", why);
    if (const std::string why = type_refusal("preconditioner (PETSc PC type)", PCList, options_.pc); !why.empty())
      refuse("pc", why);
    insert_options();
  }
  PetscSolver(const PetscSolver&) = delete;
  PetscSolver& operator=(const PetscSolver&) = delete;
  ~PetscSolver() override {
    for (const std::string& name : inserted_) PetscOptionsClearValue(nullptr, ("-" + prefix_ + name).c_str());
  }

  [[nodiscard]] std::string name() const override { return options_.name; }

  void set_rigid_body_modes(const Matrix& modes, int block_size) override {
    modes_ = modes;
    block_size_ = block_size;
  }
  [[nodiscard]] bool wants_rigid_body_modes() const override { return true; }

  Vector solve(const SparseMatrix& K, const Vector& f, SolveReport& report) override {
    const PetscInt n = K.rows();
    const bool with_modes = modes_.rows() == n && modes_.cols() > 0;
    auto t0 = std::chrono::steady_clock::now();
    OwnedMat A;
    copy_to_aij(K, options_.symmetric, block_size_, A);
    OwnedNullSpace near_null;
    if (with_modes) set_near_null_space(A.object, near_null);
    OwnedKsp ksp;
    PC pc = nullptr;
    check(KSPCreate(PETSC_COMM_SELF, &ksp.object), "KSPCreate");
    check(KSPSetOptionsPrefix(ksp.object, prefix_.c_str()), "KSPSetOptionsPrefix");
    check(KSPSetOperators(ksp.object, A.object, A.object), "KSPSetOperators");
    check(KSPSetType(ksp.object, options_.ksp.c_str()), "KSPSetType");
    check(KSPGetPC(ksp.object, &pc), "KSPGetPC");
    check(PCSetType(pc, options_.pc.c_str()), "PCSetType");
    check(KSPSetTolerances(ksp.object, options_.rtol, PETSC_DEFAULT, PETSC_DEFAULT, options_.max_iterations),
          "KSPSetTolerances");
    if (options_.right_preconditioning) check(KSPSetPCSide(ksp.object, PC_RIGHT), "KSPSetPCSide");
    if (options_.unpreconditioned_norm) check(KSPSetNormType(ksp.object, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    // The first entry is the initial residual's norm (x0 = 0: that of f in the KSP's norm).
    check(KSPSetResidualHistory(ksp.object, nullptr, PETSC_DECIDE, PETSC_TRUE), "KSPSetResidualHistory");
    check(KSPSetFromOptions(ksp.object), "KSPSetFromOptions");
    check(KSPSetUp(ksp.object), "KSPSetUp (the preconditioner's set-up)");
    report.factor_seconds = seconds_since(t0);

    t0 = std::chrono::steady_clock::now();
    OwnedVec b, x;
    copy_to_vec(f.data(), n, b);
    check(VecDuplicate(b.object, &x.object), "VecDuplicate");
    check(KSPSolve(ksp.object, b.object, x.object), "KSPSolve");
    report.solve_seconds = seconds_since(t0);
    refuse_unused_options();
    report.iterative = read_report(ksp.object, pc, with_modes ? static_cast<int>(modes_.cols()) : 0);
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    check(KSPGetConvergedReason(ksp.object, &reason), "KSPGetConvergedReason");
    if (reason < 0) {
      const IterativeSolveReport& it = *report.iterative;
      std::ostringstream message;
      message << options_.name << ": the Krylov solve (" << it.ksp << " + " << it.pc
              << ") did not converge: " << KSPConvergedReasons[reason] << " after " << it.iterations
              << " iterations, relative residual " << it.final_relative_residual << " (" << it.norm << " norm; rtol "
              << it.rtol << ")." << reason_hint(reason);
      throw NumericalError(message.str());
    }
    Vector u = to_vector(x.object, n);
    if (estimate_condition_) {
      double norm1 = 0.0;
      for (Index j = 0; j < K.outerSize(); ++j) norm1 = std::max(norm1, K.col(j).cwiseAbs().sum());
      report.condition_estimate = norm1 * inverse_one_norm_estimate(n, [&](const Vector& rhs) {
                                    OwnedVec r, y;
                                    copy_to_vec(rhs.data(), n, r);
                                    check(VecDuplicate(r.object, &y.object), "VecDuplicate");
                                    check(KSPSolve(ksp.object, r.object, y.object), "KSPSolve");
                                    KSPConvergedReason inner = KSP_CONVERGED_ITERATING;
                                    check(KSPGetConvergedReason(ksp.object, &inner), "KSPGetConvergedReason");
                                    if (inner < 0)
                                      throw NumericalError(options_.name +
                                                           ": a solve of the condition estimate (Hager) did not "
                                                           "converge: " +
                                                           KSPConvergedReasons[inner]);
                                    return to_vector(y.object, n);
                                  });
    }
    return u;
  }

 private:
  [[noreturn]] void refuse(const std::string& key, const std::string& why) const {
    if (options_.refuse) options_.refuse(key, why);
    throw InputError("key '" + key + "': " + why);
  }

  // The options string with every option name prefixed: "-pc_gamg_threshold 0.05" becomes
  // "-xefg3_pc_gamg_threshold 0.05". A token that starts with '-' and then a digit or '.' is a
  // (negative) value.
  void insert_options() {
    std::istringstream tokens(options_.options);
    std::string token, rewritten;
    while (tokens >> token) {
      const bool is_name = token.size() > 1 && token[0] == '-' &&
                           std::isdigit(static_cast<unsigned char>(token[1])) == 0 && token[1] != '.';
      if (is_name) {
        if (std::isalpha(static_cast<unsigned char>(token[1])) == 0)
          refuse("options", "'" + token + "' is not a PETSc option name (-name [value] ...)");
        inserted_.push_back(token.substr(1));
        token = "-" + prefix_ + token.substr(1);
      } else if (rewritten.empty()) {
        refuse("options", "'" + token + "' is a value before any option name (-name [value] ...)");
      }
      rewritten += (rewritten.empty() ? "" : " ") + token;
    }
    if (!rewritten.empty()) check(PetscOptionsInsertString(nullptr, rewritten.c_str()), "PetscOptionsInsertString");
  }

  // Options of this solver that PETSc never read are misspelt or belong to another method: an
  // input error, named (PETSc itself would only warn at exit with -options_left).
  void refuse_unused_options() const {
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
      refuse("options", "PETSc did not use the option(s) " + unused + " with ksp = '" + options_.ksp + "', pc = '" +
                            options_.pc + "' (misspelt, or not an option of this method)");
  }

  void set_near_null_space(::Mat A, OwnedNullSpace& near_null) const {
    const auto m = static_cast<std::size_t>(modes_.cols());
    std::vector<OwnedVec> vectors(m);
    std::vector<::Vec> handles(m);
    for (std::size_t k = 0; k < m; ++k) {
      copy_to_vec(modes_.col(static_cast<Index>(k)).data(), modes_.rows(), vectors[k]);
      handles[k] = vectors[k].object;
    }
    check(MatNullSpaceCreate(PETSC_COMM_SELF, PETSC_FALSE, static_cast<PetscInt>(m), handles.data(), &near_null.object),
          "MatNullSpaceCreate");
    check(MatSetNearNullSpace(A, near_null.object), "MatSetNearNullSpace");
  }

  IterativeSolveReport read_report(KSP ksp, PC pc, int n_modes) const {
    IterativeSolveReport r;
    KSPType ksp_type = nullptr;
    PCType pc_type = nullptr;
    check(KSPGetType(ksp, &ksp_type), "KSPGetType");
    check(PCGetType(pc, &pc_type), "PCGetType");
    r.ksp = ksp_type != nullptr ? ksp_type : "";
    r.pc = pc_type != nullptr ? pc_type : "";
    KSPNormType norm = KSP_NORM_DEFAULT;
    check(KSPGetNormType(ksp, &norm), "KSPGetNormType");
    r.norm = norm == KSP_NORM_UNPRECONDITIONED ? "unpreconditioned 2-norm of f - K u"
             : norm == KSP_NORM_PRECONDITIONED ? "preconditioned residual 2-norm"
             : norm == KSP_NORM_NATURAL        ? "natural norm (r^T B r)^(1/2)"
                                               : "none";
    PetscReal rtol = 0.0;
    PetscInt max_iterations = 0;
    check(KSPGetTolerances(ksp, &rtol, nullptr, nullptr, &max_iterations), "KSPGetTolerances");
    r.rtol = rtol;
    r.max_iterations = max_iterations;
    PetscInt iterations = 0;
    check(KSPGetIterationNumber(ksp, &iterations), "KSPGetIterationNumber");
    r.iterations = iterations;
    const PetscReal* history = nullptr;
    PetscInt n_history = 0;
    check(KSPGetResidualHistory(ksp, &history, &n_history), "KSPGetResidualHistory");
    PetscReal final_norm = 0.0;
    check(KSPGetResidualNorm(ksp, &final_norm), "KSPGetResidualNorm");
    const double initial = n_history > 0 ? history[0] : 0.0;
    r.final_relative_residual = initial > 0.0 ? final_norm / initial : final_norm;
    r.near_null_space = n_modes;
    return r;
  }

  static Vector to_vector(::Vec v, PetscInt n) {
    const PetscScalar* a = nullptr;
    check(VecGetArrayRead(v, &a), "VecGetArrayRead");
    Vector out = Eigen::Map<const Vector>(a, n);
    check(VecRestoreArrayRead(v, &a), "VecRestoreArrayRead");
    return out;
  }

  PetscSolverOptions options_;
  std::string prefix_;
  std::vector<std::string> inserted_;
  Matrix modes_;
  int block_size_ = 1;
  static inline std::atomic<int> next_prefix_{0};
};

}  // namespace

void ensure_petsc_session() {
  PetscSession::ensure();
}

std::unique_ptr<LinearSolver> make_petsc_solver(const PetscSolverOptions& options) {
  return std::make_unique<PetscSolver>(options);
}

}  // namespace xefg
