// The checkpoint of a forming run (checkpoint.bin in the run folder): the current
// discretisation's mesh and reference time, the solver's state (framework SolverSnapshot), the
// step size the stepping tries next, the counters, and the run's record so far (force.csv
// rows, the .pvd entries, remaps, snapshots, Newton residuals) as exact JSON. A restart
// rebuilds the method on the saved mesh and continues bit for bit.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/assembly/quasi_static.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

struct FormingCheckpoint {
  Mesh<2> mesh;        ///< the reference of the current discretisation
  double t_ref = 0.0;  ///< its load time
  SolverSnapshot solver;
  double next_step = 0.0;
  std::int64_t step = 0, steps_since_remap = 0, last_vtu = -1, iterations = 0;
  bool remap_pending = false;  ///< the step at the checkpoint asked for a re-discretisation
  std::vector<Vec<2>> probes;  ///< the probes' material points in the current reference
  nlohmann::json record;       ///< rows, pvd, remaps, snapshots, residuals, strokes, forces, timings
};

void write_forming_checkpoint(const std::filesystem::path& path, const FormingCheckpoint& c);
/// InputError naming the file when it is missing, not a forming checkpoint (of this format
/// version), or corrupt: a checksum or length mismatch, an index out of range, a non-finite state.
FormingCheckpoint read_forming_checkpoint(const std::filesystem::path& path);

}  // namespace xefg
