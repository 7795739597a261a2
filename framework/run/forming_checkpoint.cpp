#include "framework/run/forming_checkpoint.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/error.hpp"
#include "framework/io/binary_io.hpp"
#include "framework/mesh/mesh_archive.hpp"

namespace xefg::apps {

namespace {

// Version 3: the checksummed frame of binary_io.hpp around the payload of "XEFGFRM2" (whose
// unversioned files read their mesh dimension, 2, as the version).
constexpr binary::CheckpointFormat forming_format{{'X', 'E', 'F', 'G', 'F', 'R', 'M', '2'}, 3, "a forming run"};

void put_eigen(std::ostream& out, const Vector& v) {
  binary::put(out, static_cast<std::uint64_t>(v.size()));
  binary::put_array(out, v.data(), static_cast<std::size_t>(v.size()));
}

/// A vector of finite values (the state of a solid is finite wherever the physics holds).
std::vector<double> get_finite(binary::CheckpointReader& in, const char* what) {
  std::vector<double> values = in.get_vector<double>(what);
  in.require(std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); }),
             std::string(what) + " holds a non-finite value");
  return values;
}

Vector get_eigen(binary::CheckpointReader& in, const char* what) {
  const std::vector<double> values = get_finite(in, what);
  return Eigen::Map<const Vector>(values.data(), static_cast<Index>(values.size()));
}

void put_solver_snapshot(std::ostream& out, const SolverSnapshot& s) {
  put_eigen(out, s.u);
  put_eigen(out, s.previous_u);
  binary::put(out, static_cast<std::uint64_t>(s.committed.size()));
  for (const auto& h : s.committed) binary::put_vector(out, h);
  put_eigen(out, s.velocity);
  binary::put_vector(out, s.scalars);
  binary::put_vector(out, s.evaluation);
}

/// The snapshot's arrays; their sizes are checked against the discretisation by the solver's restore.
void get_solver_snapshot(binary::CheckpointReader& in, SolverSnapshot& s) {
  s.u = get_eigen(in, "the unknowns");
  s.previous_u = get_eigen(in, "the previous unknowns");
  s.committed.resize(in.get_count(sizeof(std::uint64_t), "the history terms"));
  for (auto& h : s.committed) h = get_finite(in, "a history term");
  s.velocity = get_eigen(in, "the velocity");
  s.scalars = get_finite(in, "the integrator's scalars");
  s.evaluation = get_finite(in, "the last evaluation");
}

}  // namespace

void write_forming_checkpoint(const std::filesystem::path& path, const FormingCheckpoint& c) {
  binary::write_checkpoint_file(path, forming_format, [&](std::ostream& out) {
    put_mesh(out, c.mesh);
    for (const double v : {c.t_ref, c.next_step, c.solver.time, c.solver.previous_time}) binary::put(out, v);
    for (const std::int64_t v : {c.step, c.steps_since_remap, c.last_vtu, c.iterations}) binary::put(out, v);
    binary::put(out, static_cast<std::uint8_t>(c.solver.indefinite));
    binary::put(out, static_cast<std::uint8_t>(c.remap_pending));
    put_solver_snapshot(out, c.solver);
    binary::put_vector(out, c.probes);
    binary::put_string(out, c.record.dump());
  });
}

FormingCheckpoint read_forming_checkpoint(const std::filesystem::path& path) {
  binary::CheckpointReader in = binary::read_checkpoint_file(path, forming_format, "set output.checkpoint_every");
  FormingCheckpoint c;
  c.mesh = get_mesh<2>(in);
  for (double* v : {&c.t_ref, &c.next_step, &c.solver.time, &c.solver.previous_time}) {
    in.get(*v, "a time");
    in.require(std::isfinite(*v), "a time is not finite");
  }
  for (std::int64_t* v : {&c.step, &c.steps_since_remap, &c.last_vtu, &c.iterations}) {
    in.get(*v, "a counter");
    in.require(*v >= -1, "a counter of " + std::to_string(*v));
  }
  c.solver.indefinite = in.get<std::uint8_t>("a flag") != 0;
  c.remap_pending = in.get<std::uint8_t>("a flag") != 0;
  get_solver_snapshot(in, c.solver);
  c.probes = in.get_vector<Vec<2>>("the probes");
  in.require(std::all_of(c.probes.begin(), c.probes.end(), [](const Vec<2>& x) { return x.allFinite(); }),
             "a probe point is not finite");
  const std::string record = in.get_string("the record");
  in.expect_end();
  try {
    c.record = nlohmann::json::parse(record);
  } catch (const std::exception& e) {
    in.corrupt("unreadable record: " + std::string(e.what()));
  }
  return c;
}

}  // namespace xefg::apps
