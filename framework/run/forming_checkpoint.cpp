#include "framework/run/forming_checkpoint.hpp"

#include <algorithm>
#include <cmath>

#include "framework/assembly/solver_snapshot_archive.hpp"
#include "framework/core/error.hpp"
#include "framework/io/checkpoint.hpp"
#include "framework/mesh/mesh_archive.hpp"

namespace xefg {

namespace {

constexpr checkpoint::Kind forming_kind{"forming", "a forming run", "set output.checkpoint_every"};

}  // namespace

// Four sections of the one checkpoint format (framework/io/checkpoint.hpp): "mesh" (the mesh
// archive), "forming" (the reference time, the step size, the counters, the flag, the probes),
// "solver" (the solver snapshot) and "record" (the run's record as JSON text).
void write_forming_checkpoint(const std::filesystem::path& path, const FormingCheckpoint& c) {
  checkpoint::Writer file(forming_kind);
  file.section("mesh", [&](std::ostream& out) { put_mesh(out, c.mesh); });
  file.section("forming", [&](std::ostream& out) {
    for (const double v : {c.t_ref, c.next_step}) binary::put(out, v);
    for (const std::int64_t v : {c.step, c.steps_since_remap, c.last_vtu, c.iterations}) binary::put(out, v);
    binary::put(out, static_cast<std::uint8_t>(c.remap_pending));
    binary::put_vector(out, c.probes);
  });
  file.section("solver", [&](std::ostream& out) { put_solver_snapshot(out, c.solver); });
  file.section("record", [&](std::ostream& out) { binary::put_string(out, c.record.dump()); });
  file.write(path);
}

FormingCheckpoint read_forming_checkpoint(const std::filesystem::path& path) {
  checkpoint::Reader file(path, forming_kind);
  FormingCheckpoint c;
  binary::CheckpointReader in = file.section("mesh");
  c.mesh = get_mesh<2>(in);
  in.expect_end();
  in = file.section("forming");
  for (double* v : {&c.t_ref, &c.next_step}) {
    in.get(*v, "a time");
    in.require(std::isfinite(*v), "a time is not finite");
  }
  for (std::int64_t* v : {&c.step, &c.steps_since_remap, &c.last_vtu, &c.iterations}) {
    in.get(*v, "a counter");
    in.require(*v >= -1, "a counter of " + std::to_string(*v));
  }
  c.remap_pending = in.get<std::uint8_t>("a flag") != 0;
  c.probes = in.get_vector<Vec<2>>("the probes");
  in.require(std::all_of(c.probes.begin(), c.probes.end(), [](const Vec<2>& x) { return x.allFinite(); }),
             "a probe point is not finite");
  in.expect_end();
  in = file.section("solver");
  c.solver = get_solver_snapshot(in);
  in.expect_end();
  in = file.section("record");
  const std::string record = in.get_string("the record");
  in.expect_end();
  file.finish();
  try {
    c.record = nlohmann::json::parse(record);
  } catch (const std::exception& e) {
    in.corrupt("unreadable record: " + std::string(e.what()));
  }
  return c;
}

}  // namespace xefg
