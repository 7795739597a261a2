// The MPI side of a distributed run: the collective operations of framework/core/parallel.hpp
// over PETSC_COMM_WORLD, and the distributed PETSc solver (petsc_distributed.hpp).
#include "framework/solvers/petsc_distributed.hpp"

#include <petscksp.h>

#include <algorithm>
#include <chrono>
#include <utility>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/core/parallel.hpp"
#include "framework/solvers/petsc_internal.hpp"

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

using namespace petsc;  // NOLINT(google-build-using-namespace): the PETSc toolkit shared with the serial solver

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
      : options_(std::move(options)), prefixed_(session_stem(), options_) {}
  DistributedPetscSolver(const DistributedPetscSolver&) = delete;
  DistributedPetscSolver& operator=(const DistributedPetscSolver&) = delete;
  ~DistributedPetscSolver() override = default;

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
    OwnedMat A;
    {
      OwnedMat pattern;
      check(MatCreate(PETSC_COMM_WORLD, &pattern.object), "MatCreate");
      check(MatSetType(pattern.object, MATPREALLOCATOR), "MatSetType(preallocator)");
      check(MatSetSizes(pattern.object, n_local, n_local, n, n), "MatSetSizes");
      check(MatSetBlockSize(pattern.object, block), "MatSetBlockSize");
      check(MatSetUp(pattern.object), "MatSetUp");
      add_part(pattern.object, s.K, own.global, options_.symmetric);
      check(MatCreate(PETSC_COMM_WORLD, &A.object), "MatCreate");
      check(MatSetType(A.object, MATAIJ), "MatSetType");
      check(MatSetSizes(A.object, n_local, n_local, n, n), "MatSetSizes");
      check(MatSetBlockSize(A.object, block), "MatSetBlockSize");
      check(MatPreallocatorPreallocate(pattern.object, PETSC_TRUE, A.object), "MatPreallocatorPreallocate");
    }
    add_part(A.object, s.K, own.global, options_.symmetric);
    MatInfo info;
    check(MatGetInfo(A.object, MAT_GLOBAL_SUM, &info), "MatGetInfo");
    global_nonzeros_ = static_cast<Index>(info.nz_used);
    OwnedVec b, x;
    check(MatCreateVecs(A.object, &x.object, &b.object), "MatCreateVecs");
    std::vector<PetscInt> rows;
    std::vector<double> values;
    for (Index i = 0; i < s.f.size(); ++i)
      if (s.f[i] != 0.0) rows.push_back(own.global[static_cast<std::size_t>(i)]), values.push_back(s.f[i]);
    check(VecSetValues(b.object, static_cast<PetscInt>(rows.size()), rows.data(), values.data(), ADD_VALUES),
          "VecSetValues");
    check(VecAssemblyBegin(b.object), "VecAssemblyBegin");
    check(VecAssemblyEnd(b.object), "VecAssemblyEnd");
    OwnedNullSpace near_null;
    std::vector<OwnedVec> mode_vectors(static_cast<std::size_t>(s.modes.cols()));
    if (s.modes.cols() > 0) set_near_null_space(A.object, s, mode_vectors, near_null);
    OwnedKsp ksp;
    check(KSPCreate(PETSC_COMM_WORLD, &ksp.object), "KSPCreate");
    configure_ksp(ksp.object, A.object, options_, prefixed_.prefix());
    check(KSPSetFromOptions(ksp.object), "KSPSetFromOptions");
    distribute_seconds_ = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    check(KSPSetUp(ksp.object), "KSPSetUp (the preconditioner's set-up)");
    report.factor_seconds = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    check(KSPSolve(ksp.object, b.object, x.object), "KSPSolve");
    report.solve_seconds = seconds_since(t0);
    report.selection = selection_;
    report.iterative = read_report(ksp.object, static_cast<int>(s.modes.cols()));
    report.relative_residual = true_relative_residual(A.object, b.object, x.object);
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    check(KSPGetConvergedReason(ksp.object, &reason), "KSPGetConvergedReason");
    prefixed_.refuse_unused(options_);
    if (reason < 0)
      throw NumericalError(
          divergence_message(options_.name + ": the distributed Krylov solve", *report.iterative, reason));
    // As check_solution (linear_solver.cpp) bounds a serial solve's true residual.
    if (const double limit = std::max(1e-6, 100.0 * options_.rtol); report.relative_residual > limit)
      throw NumericalError(options_.name + ": relative residual " + std::to_string(report.relative_residual) +
                           " after the distributed solve (limit " + std::to_string(limit) +
                           "); the system is singular or very ill-conditioned");
    return gathered(x.object, own);
  }

 private:
  // PETSc started before the options go in; the stem of the options' prefix.
  static std::string session_stem() {
    ensure_petsc_session();
    return "xefgd";
  }

  // The modes' owned rows, in the global numbering.
  void set_near_null_space(::Mat A, const PartitionedSystem& s, std::vector<OwnedVec>& vectors,
                           OwnedNullSpace& near_null) const {
    const DofOwnership& own = s.ownership;
    const PetscInt lo = own.first[static_cast<std::size_t>(parallel::rank())];
    std::vector<::Vec> handles;
    for (Index k = 0; k < s.modes.cols(); ++k) {
      auto& v = vectors[static_cast<std::size_t>(k)];
      check(MatCreateVecs(A, &v.object, nullptr), "MatCreateVecs");
      PetscScalar* a = nullptr;
      check(VecGetArray(v.object, &a), "VecGetArray");
      const PetscInt n_local = own.n_owned(parallel::rank());
      for (Index i = 0; i < s.modes.rows(); ++i) {
        const PetscInt g = own.global[static_cast<std::size_t>(i)] - lo;
        if (g >= 0 && g < n_local) a[g] = s.modes(i, k);
      }
      check(VecRestoreArray(v.object, &a), "VecRestoreArray");
      handles.push_back(v.object);
    }
    check(MatNullSpaceCreate(PETSC_COMM_WORLD, PETSC_FALSE, static_cast<PetscInt>(handles.size()), handles.data(),
                             &near_null.object),
          "MatNullSpaceCreate");
    check(MatSetNearNullSpace(A, near_null.object), "MatSetNearNullSpace");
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
    OwnedVec r;
    check(VecDuplicate(b, &r.object), "VecDuplicate");
    check(MatMult(A, x, r.object), "MatMult");
    check(VecAYPX(r.object, -1.0, b), "VecAYPX");
    PetscReal rn = 0.0, bn = 0.0;
    check(VecNorm(r.object, NORM_2, &rn), "VecNorm");
    check(VecNorm(b, NORM_2, &bn), "VecNorm");
    return rn / (bn > 0.0 ? bn : 1.0);
  }

  // x whole on every rank (VecScatterCreateToAll), back in xefg's numbering.
  static Vector gathered(::Vec x, const DofOwnership& own) {
    Owned<VecScatter, VecScatterDestroy> scatter;
    OwnedVec all;
    check(VecScatterCreateToAll(x, &scatter.object, &all.object), "VecScatterCreateToAll");
    check(VecScatterBegin(scatter.object, x, all.object, INSERT_VALUES, SCATTER_FORWARD), "VecScatterBegin");
    check(VecScatterEnd(scatter.object, x, all.object, INSERT_VALUES, SCATTER_FORWARD), "VecScatterEnd");
    const PetscScalar* a = nullptr;
    check(VecGetArrayRead(all.object, &a), "VecGetArrayRead");
    Vector u(static_cast<Index>(own.global.size()));
    for (Index i = 0; i < u.size(); ++i) u[i] = a[own.global[static_cast<std::size_t>(i)]];
    check(VecRestoreArrayRead(all.object, &a), "VecRestoreArrayRead");
    return u;
  }

  PetscSolverOptions options_;
  PrefixedOptions prefixed_;
};

}  // namespace

std::unique_ptr<PartitionedSolver> make_distributed_petsc_solver(const PetscSolverOptions& options) {
  return std::make_unique<DistributedPetscSolver>(options);
}

}  // namespace xefg
