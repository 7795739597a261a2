// The MPI side of a distributed run: the collective operations of framework/core/parallel.hpp
// over PETSC_COMM_WORLD, and the distributed PETSc solver (petsc_distributed.hpp).
#include "framework/solvers/petsc_distributed.hpp"

#include <petscksp.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <sstream>
#include <utility>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/core/parallel.hpp"

namespace xefg {
namespace parallel {
namespace {

bool mpi_running() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  return initialised != 0 && finalised == 0;
}

}  // namespace

bool available() {
  return true;
}

void start() {
  if (launch_from_environment().size > 1) ensure_petsc_session();
}

int rank() {
  int r = 0;
  if (mpi_running()) MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int n = 1;
  if (mpi_running()) MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

void sum(std::span<double> values) {
  if (size() > 1 && !values.empty())
    MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

std::vector<double> gather(double value) {
  std::vector<double> all(static_cast<std::size_t>(size()), value);
  if (all.size() > 1) MPI_Allgather(&value, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

int max(int value) {
  if (size() > 1) MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return value;
}

void agree(const std::exception_ptr& failure) {
  const int n = size();
  if (n == 1) {
    if (failure) std::rethrow_exception(failure);
    return;
  }
  const int me = rank();
  int first = failure ? me : n;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == n) return;
  // The failing rank's kind (1 input, 2 numerical, 3 other) and message, to every rank.
  int kind = 3;
  std::string message;
  if (me == first) {
    try {
      std::rethrow_exception(failure);
    } catch (const InputError& e) {
      kind = 1, message = e.what();
    } catch (const NumericalError& e) {
      kind = 2, message = e.what();
    } catch (const std::exception& e) {
      message = e.what();
    } catch (...) {
      message = "unknown exception";
    }
  }
  int header[2] = {kind, static_cast<int>(message.size())};
  MPI_Bcast(header, 2, MPI_INT, first, MPI_COMM_WORLD);
  message.resize(static_cast<std::size_t>(header[1]));
  MPI_Bcast(message.data(), header[1], MPI_CHAR, first, MPI_COMM_WORLD);
  if (me == first) std::rethrow_exception(failure);
  const std::string text = message + " (on rank " + std::to_string(first) + ")";
  if (header[0] == 1) throw InputError(text);
  if (header[0] == 2) throw NumericalError(text);
  throw Error(text);
}

}  // namespace parallel

namespace {

void check(PetscErrorCode code, const char* call) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw NumericalError(std::string("PETSc (distributed): ") + call + " failed (" + (text != nullptr ? text : "error") +
                       ")");
}

/// Destroys a PETSc object at scope exit.
template <class T, PetscErrorCode (*destroy)(T*)>
struct Handle {
  Handle() = default;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (p != nullptr) destroy(&p);
  }
  T p = nullptr;
};

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// Adds the part K (xefg numbering) into A (global rows of `global`). A symmetric K's CSC
/// columns are its rows (AIJ inserts whole rows fastest); otherwise each column is a column.
void add_part(::Mat A, const SparseMatrix& K, const std::vector<Index>& global, bool symmetric) {
  std::vector<PetscInt> indices;
  for (Index j = 0; j < K.outerSize(); ++j) {
    indices.clear();
    for (SparseMatrix::InnerIterator it(K, j); it; ++it) indices.push_back(global[static_cast<std::size_t>(it.row())]);
    if (indices.empty()) continue;
    const PetscInt line = global[static_cast<std::size_t>(j)];
    const auto n = static_cast<PetscInt>(indices.size());
    const double* v = K.valuePtr() + K.outerIndexPtr()[j];
    if (symmetric)
      check(MatSetValues(A, 1, &line, n, indices.data(), v, ADD_VALUES), "MatSetValues");
    else
      check(MatSetValues(A, n, indices.data(), 1, &line, v, ADD_VALUES), "MatSetValues");
  }
  check(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

class DistributedPetscSolver final : public PartitionedSolver {
 public:
  explicit DistributedPetscSolver(PetscSolverOptions options)
      : options_(std::move(options)), prefix_("xefgd" + std::to_string(next_prefix_++) + "_") {
    ensure_petsc_session();
    insert_options();
  }
  DistributedPetscSolver(const DistributedPetscSolver&) = delete;
  DistributedPetscSolver& operator=(const DistributedPetscSolver&) = delete;
  ~DistributedPetscSolver() override {
    for (const std::string& name : inserted_) PetscOptionsClearValue(nullptr, ("-" + prefix_ + name).c_str());
  }

  [[nodiscard]] std::string name() const override { return options_.name; }
  [[nodiscard]] bool wants_rigid_body_modes() const override { return true; }
  Vector solve(const SparseMatrix&, const Vector&, SolveReport&) override {
    throw Error(options_.name + " (distributed): a distributed run solves partitioned systems (solve_partitioned)");
  }

  Vector solve_partitioned(const PartitionedSystem& s, SolveReport& report) override {
    if (!s.K.isCompressed()) throw Error("solve_partitioned: the part's matrix is not compressed");
    const DofOwnership& own = s.ownership;
    const int me = parallel::rank();
    const auto n = static_cast<PetscInt>(own.global.size());
    const PetscInt n_local = own.n_owned(me);
    const int block = s.block_size > 1 && n_local % s.block_size == 0 && n % s.block_size == 0 ? s.block_size : 1;
    auto t0 = std::chrono::steady_clock::now();
    Handle<::Mat, MatDestroy> A;
    {
      Handle<::Mat, MatDestroy> pattern;
      check(MatCreate(PETSC_COMM_WORLD, &pattern.p), "MatCreate");
      check(MatSetType(pattern.p, MATPREALLOCATOR), "MatSetType(preallocator)");
      check(MatSetSizes(pattern.p, n_local, n_local, n, n), "MatSetSizes");
      check(MatSetBlockSize(pattern.p, block), "MatSetBlockSize");
      check(MatSetUp(pattern.p), "MatSetUp");
      add_part(pattern.p, s.K, own.global, options_.symmetric);
      check(MatCreate(PETSC_COMM_WORLD, &A.p), "MatCreate");
      check(MatSetType(A.p, MATAIJ), "MatSetType");
      check(MatSetSizes(A.p, n_local, n_local, n, n), "MatSetSizes");
      check(MatSetBlockSize(A.p, block), "MatSetBlockSize");
      check(MatPreallocatorPreallocate(pattern.p, PETSC_TRUE, A.p), "MatPreallocatorPreallocate");
    }
    add_part(A.p, s.K, own.global, options_.symmetric);
    MatInfo info;
    check(MatGetInfo(A.p, MAT_GLOBAL_SUM, &info), "MatGetInfo");
    global_nonzeros_ = static_cast<Index>(info.nz_used);
    Handle<::Vec, VecDestroy> b, x;
    check(MatCreateVecs(A.p, &x.p, &b.p), "MatCreateVecs");
    std::vector<PetscInt> rows;
    std::vector<double> values;
    for (Index i = 0; i < s.f.size(); ++i)
      if (s.f[i] != 0.0) rows.push_back(own.global[static_cast<std::size_t>(i)]), values.push_back(s.f[i]);
    check(VecSetValues(b.p, static_cast<PetscInt>(rows.size()), rows.data(), values.data(), ADD_VALUES),
          "VecSetValues");
    check(VecAssemblyBegin(b.p), "VecAssemblyBegin");
    check(VecAssemblyEnd(b.p), "VecAssemblyEnd");
    Handle<MatNullSpace, MatNullSpaceDestroy> near_null;
    std::vector<Handle<::Vec, VecDestroy>> mode_vectors(static_cast<std::size_t>(s.modes.cols()));
    if (s.modes.cols() > 0) set_near_null_space(A.p, s, mode_vectors, near_null);
    Handle<KSP, KSPDestroy> ksp;
    PC pc = nullptr;
    check(KSPCreate(PETSC_COMM_WORLD, &ksp.p), "KSPCreate");
    check(KSPSetOptionsPrefix(ksp.p, prefix_.c_str()), "KSPSetOptionsPrefix");
    check(KSPSetOperators(ksp.p, A.p, A.p), "KSPSetOperators");
    check(KSPSetType(ksp.p, options_.ksp.c_str()), "KSPSetType");
    check(KSPGetPC(ksp.p, &pc), "KSPGetPC");
    check(PCSetType(pc, options_.pc.c_str()), "PCSetType");
    check(KSPSetTolerances(ksp.p, options_.rtol, PETSC_DEFAULT, PETSC_DEFAULT, options_.max_iterations),
          "KSPSetTolerances");
    if (options_.right_preconditioning) check(KSPSetPCSide(ksp.p, PC_RIGHT), "KSPSetPCSide");
    if (options_.unpreconditioned_norm) check(KSPSetNormType(ksp.p, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
    check(KSPSetFromOptions(ksp.p), "KSPSetFromOptions");
    distribute_seconds_ = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    check(KSPSetUp(ksp.p), "KSPSetUp (the preconditioner's set-up)");
    report.factor_seconds = seconds(t0);
    t0 = std::chrono::steady_clock::now();
    check(KSPSolve(ksp.p, b.p, x.p), "KSPSolve");
    report.solve_seconds = seconds(t0);
    report.selection = selection_;
    report.iterative = read_report(ksp.p, static_cast<int>(s.modes.cols()));
    report.relative_residual = true_relative_residual(A.p, b.p, x.p);
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    check(KSPGetConvergedReason(ksp.p, &reason), "KSPGetConvergedReason");
    if (reason < 0) {
      std::ostringstream message;
      message << options_.name << ": the distributed Krylov solve (" << options_.ksp << " + " << options_.pc
              << ") did not converge: " << KSPConvergedReasons[reason] << " after " << report.iterative->iterations
              << " iterations, relative residual " << report.iterative->final_relative_residual;
      throw NumericalError(message.str());
    }
    // As check_solution (linear_solver.cpp) bounds a serial solve's true residual.
    if (const double limit = std::max(1e-6, 100.0 * options_.rtol); report.relative_residual > limit)
      throw NumericalError(options_.name + ": relative residual " + std::to_string(report.relative_residual) +
                           " after the distributed solve (limit " + std::to_string(limit) +
                           "); the system is singular or very ill-conditioned");
    return gathered(x.p, own);
  }

 private:
  // The options string, each name prefixed with this solver's prefix (as the serial entry does).
  void insert_options() {
    std::istringstream tokens(options_.options);
    std::string token, rewritten;
    while (tokens >> token) {
      if (token.size() > 1 && token[0] == '-' && std::isalpha(static_cast<unsigned char>(token[1])) != 0) {
        inserted_.push_back(token.substr(1));
        token = "-" + prefix_ + token.substr(1);
      }
      rewritten += (rewritten.empty() ? "" : " ") + token;
    }
    if (!rewritten.empty()) check(PetscOptionsInsertString(nullptr, rewritten.c_str()), "PetscOptionsInsertString");
  }

  // The modes' owned rows, in the global numbering.
  void set_near_null_space(::Mat A, const PartitionedSystem& s, std::vector<Handle<::Vec, VecDestroy>>& vectors,
                           Handle<MatNullSpace, MatNullSpaceDestroy>& near_null) const {
    const DofOwnership& own = s.ownership;
    const PetscInt lo = own.first[static_cast<std::size_t>(parallel::rank())];
    std::vector<::Vec> handles;
    for (Index k = 0; k < s.modes.cols(); ++k) {
      auto& v = vectors[static_cast<std::size_t>(k)];
      check(MatCreateVecs(A, &v.p, nullptr), "MatCreateVecs");
      PetscScalar* a = nullptr;
      check(VecGetArray(v.p, &a), "VecGetArray");
      const PetscInt n_local = own.n_owned(parallel::rank());
      for (Index i = 0; i < s.modes.rows(); ++i) {
        const PetscInt g = own.global[static_cast<std::size_t>(i)] - lo;
        if (g >= 0 && g < n_local) a[g] = s.modes(i, k);
      }
      check(VecRestoreArray(v.p, &a), "VecRestoreArray");
      handles.push_back(v.p);
    }
    check(MatNullSpaceCreate(PETSC_COMM_WORLD, PETSC_FALSE, static_cast<PetscInt>(handles.size()), handles.data(),
                             &near_null.p),
          "MatNullSpaceCreate");
    check(MatSetNearNullSpace(A, near_null.p), "MatSetNearNullSpace");
  }

  IterativeSolveReport read_report(KSP ksp, int n_modes) const {
    IterativeSolveReport r;
    r.ksp = options_.ksp;
    r.pc = options_.pc;
    r.norm = options_.unpreconditioned_norm ? "unpreconditioned 2-norm of f - K u" : "the KSP's default norm";
    PetscReal rtol = 0.0;
    PetscInt max_iterations = 0, iterations = 0;
    check(KSPGetTolerances(ksp, &rtol, nullptr, nullptr, &max_iterations), "KSPGetTolerances");
    check(KSPGetIterationNumber(ksp, &iterations), "KSPGetIterationNumber");
    r.rtol = rtol;
    r.max_iterations = max_iterations;
    r.iterations = iterations;
    PetscReal final_norm = 0.0, initial = 0.0;
    check(KSPGetResidualNorm(ksp, &final_norm), "KSPGetResidualNorm");
    ::Vec rhs = nullptr;
    check(KSPGetRhs(ksp, &rhs), "KSPGetRhs");
    check(VecNorm(rhs, NORM_2, &initial), "VecNorm");
    r.final_relative_residual = initial > 0.0 ? final_norm / initial : final_norm;
    r.near_null_space = n_modes;
    return r;
  }

  static double true_relative_residual(::Mat A, ::Vec b, ::Vec x) {
    Handle<::Vec, VecDestroy> r;
    check(VecDuplicate(b, &r.p), "VecDuplicate");
    check(MatMult(A, x, r.p), "MatMult");
    check(VecAYPX(r.p, -1.0, b), "VecAYPX");
    PetscReal rn = 0.0, bn = 0.0;
    check(VecNorm(r.p, NORM_2, &rn), "VecNorm");
    check(VecNorm(b, NORM_2, &bn), "VecNorm");
    return rn / (bn > 0.0 ? bn : 1.0);
  }

  // x whole on every rank (VecScatterCreateToAll), back in xefg's numbering.
  static Vector gathered(::Vec x, const DofOwnership& own) {
    Handle<VecScatter, VecScatterDestroy> scatter;
    Handle<::Vec, VecDestroy> all;
    check(VecScatterCreateToAll(x, &scatter.p, &all.p), "VecScatterCreateToAll");
    check(VecScatterBegin(scatter.p, x, all.p, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    check(VecScatterEnd(scatter.p, x, all.p, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    const PetscScalar* a = nullptr;
    check(VecGetArrayRead(all.p, &a), "VecGetArrayRead");
    Vector u(static_cast<Index>(own.global.size()));
    for (Index i = 0; i < u.size(); ++i) u[i] = a[own.global[static_cast<std::size_t>(i)]];
    check(VecRestoreArrayRead(all.p, &a), "VecRestoreArrayRead");
    return u;
  }

  PetscSolverOptions options_;
  std::string prefix_;
  std::vector<std::string> inserted_;
  static inline std::atomic<int> next_prefix_{0};
};

}  // namespace

std::unique_ptr<PartitionedSolver> make_distributed_petsc_solver(const PetscSolverOptions& options) {
  return std::make_unique<DistributedPetscSolver>(options);
}

}  // namespace xefg
