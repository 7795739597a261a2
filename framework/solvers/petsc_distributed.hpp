// The PETSc solver of a distributed run (mpirun -n P, P > 1): the ranks' parts of the system
// (PartitionedSystem) summed into one MPIAIJ matrix on PETSc's world communicator, rows owned
// by DofOwnership's ranges, preallocated from the parts' patterns (MATPREALLOCATOR: a rank's
// entries in rows of another rank travel through PETSc's stash, as their values do); the same
// Krylov method and preconditioner as the serial entry, the near-null space restricted to the
// owned rows, and the solution gathered whole on every rank. PETSc's headers stay in the .cpp.
#pragma once

#include <memory>

#include "framework/solvers/partitioned_solver.hpp"
#include "framework/solvers/petsc_solver.hpp"

namespace xefg {

/// The distributed counterpart of make_petsc_solver (the same options; InputError through
/// options.refuse for an unknown KSP or PC type).
std::unique_ptr<PartitionedSolver> make_distributed_petsc_solver(const PetscSolverOptions& options);

}  // namespace xefg
