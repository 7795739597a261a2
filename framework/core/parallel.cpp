// The launch's size and rank from the environment (parallel.hpp), and, in a build without PETSc,
// the one-process forms of the collective operations (with PETSc they are MPI's, in
// framework/solvers/petsc_distributed.cpp).
#include "framework/core/parallel.hpp"

#include <cstdlib>
#include <string>

namespace xefg::parallel {
namespace {

/// The integer value of an environment variable, or `otherwise` when unset or not a number.
int environment_int(const char* name, int otherwise) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return otherwise;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  return *end == '\0' && value >= 0 ? static_cast<int>(value) : otherwise;
}

}  // namespace

Launch launch_from_environment() {
  if (const int size = environment_int("OMPI_COMM_WORLD_SIZE", -1); size > 0)
    return {size, environment_int("OMPI_COMM_WORLD_RANK", 0)};
  if (const int size = environment_int("PMI_SIZE", -1); size > 0) return {size, environment_int("PMI_RANK", 0)};
  if (const int rank = environment_int("PMIX_RANK", -1); rank >= 0) return {rank > 0 ? 2 : 1, rank};
  return {};
}

#if !XEFG_HAVE_PETSC
bool available() {
  return false;
}
void start() {}
int rank() {
  return 0;
}
int size() {
  return 1;
}
void sum(std::span<double>) {}
std::vector<double> gather(double value) {
  return {value};
}
int max(int value) {
  return value;
}
void agree(const std::exception_ptr& failure) {
  if (failure) std::rethrow_exception(failure);
}
#endif

}  // namespace xefg::parallel
