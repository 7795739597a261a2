// The ranks of a distributed run (`mpirun -n P xefg run ...`): this process's rank and the few
// collective operations the partitioned static solve needs, over MPI's world communicator.
// Without a launch of more than one process (or in a build without PETSc) the run is rank 0 of
// 1 and every operation is the identity. MPI's headers stay in the .cpp that implements these
// (framework/solvers/petsc_distributed.cpp; framework/core/parallel.cpp without PETSc).
#pragma once

#include <exception>
#include <span>
#include <string>
#include <vector>

namespace xefg::parallel {

/// What the launcher says about this process before MPI starts: Open MPI's
/// OMPI_COMM_WORLD_SIZE / OMPI_COMM_WORLD_RANK, else PMI_SIZE / PMI_RANK (MPICH, Slurm), else
/// PMIX_RANK (rank only; size unknown, reported as 2 when the rank is > 0). {1, 0} outside a
/// launch.
struct Launch {
  int size = 1;
  int rank = 0;
};
Launch launch_from_environment();

/// True when this build can run distributed (XEFG_PETSC: PETSc over MPI).
bool available();

/// Starts MPI and PETSc for a launch of size > 1 (no-op otherwise, and in a build without
/// PETSc); after it rank() and size() are MPI's.
void start();

int rank();
int size();

/// Element-wise sum over the ranks, in place (MPI_Allreduce).
void sum(std::span<double> values);
/// Every rank's value, in rank order, on every rank (MPI_Allgather).
std::vector<double> gather(double value);
/// The largest of the ranks' values (MPI_Allreduce MAX).
int max(int value);

/// A collective step's outcome agreed by all ranks, so that no rank waits in a collective call
/// the others never reach. Every rank calls it with its own failure (null: succeeded); when any
/// rank failed every rank throws: the lowest failing rank's exception is rethrown there, and the
/// others throw the same kind (InputError, NumericalError, else Error) with its message, so every
/// rank exits with the same code and rank 0 can write the failed summary.
void agree(const std::exception_ptr& failure);

}  // namespace xefg::parallel
