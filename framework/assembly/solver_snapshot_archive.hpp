// A solver's restartable state (SolverSnapshot, solid_solver.hpp) as the records of a
// checkpoint section (framework/io/checkpoint.hpp), exactly (bit for bit): the unknowns, their
// times, the LU choice, every term's committed history and explicit dynamics' velocity,
// scalars and last evaluation. The reader checks what it can without the discretisation (every
// value finite, every length within the section); the solver's restore() checks the sizes.
#pragma once

#include <iosfwd>

#include "framework/assembly/solid_solver.hpp"
#include "framework/core/binary_io.hpp"

namespace xefg {

void put_solver_snapshot(std::ostream& out, const SolverSnapshot& s);
/// Reads what put_solver_snapshot wrote; InputError "corrupt checkpoint (...)" naming the file
/// when it is short, inconsistent or holds a non-finite value.
SolverSnapshot get_solver_snapshot(binary::CheckpointReader& in);

}  // namespace xefg
