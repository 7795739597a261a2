#include "apps/forging/forming_checkpoint.hpp"

#include <cstring>
#include <fstream>

#include "framework/core/error.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/binary_io.hpp"
#include "framework/mesh/mesh_archive.hpp"

namespace xefg::apps {

namespace {

constexpr char forming_magic[8] = {'X', 'E', 'F', 'G', 'F', 'R', 'M', '2'};

void put_eigen(std::ostream& out, const Vector& v) {
  binary::put(out, static_cast<std::uint64_t>(v.size()));
  binary::put_array(out, v.data(), static_cast<std::size_t>(v.size()));
}

void get_eigen(std::istream& in, Vector& v) {
  std::vector<double> values;
  binary::get_vector(in, values);
  v = Eigen::Map<const Vector>(values.data(), static_cast<Index>(values.size()));
}

}  // namespace

void write_forming_checkpoint(const std::filesystem::path& path, const FormingCheckpoint& c) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(forming_magic, sizeof forming_magic);
    put_mesh(out, c.mesh);
    for (const double v : {c.t_ref, c.next_step, c.solver.time, c.solver.previous_time}) binary::put(out, v);
    for (const std::int64_t v : {c.step, c.steps_since_remap, c.last_vtu, c.iterations}) binary::put(out, v);
    binary::put(out, static_cast<std::uint8_t>(c.solver.indefinite));
    binary::put(out, static_cast<std::uint8_t>(c.remap_pending));
    put_eigen(out, c.solver.u);
    put_eigen(out, c.solver.previous_u);
    binary::put(out, static_cast<std::uint64_t>(c.solver.committed.size()));
    for (const auto& h : c.solver.committed) binary::put_vector(out, h);
    put_eigen(out, c.solver.velocity);
    binary::put_vector(out, c.solver.scalars);
    binary::put_vector(out, c.solver.evaluation);
    binary::put_vector(out, c.probes);
    binary::put_string(out, c.record.dump());
  });
}

FormingCheckpoint read_forming_checkpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("restart: no checkpoint " + path.string() + " (set output.checkpoint_every)");
  char magic[8];
  in.read(magic, sizeof magic);
  if (!in || std::memcmp(magic, forming_magic, sizeof magic) != 0)
    throw InputError("restart: " + path.string() + " is not the checkpoint of a forming run (of this version)");
  FormingCheckpoint c;
  c.mesh = get_mesh<2>(in);
  for (double* v : {&c.t_ref, &c.next_step, &c.solver.time, &c.solver.previous_time}) binary::get(in, *v);
  for (std::int64_t* v : {&c.step, &c.steps_since_remap, &c.last_vtu, &c.iterations}) binary::get(in, *v);
  std::uint8_t indefinite = 0, pending = 0;
  binary::get(in, indefinite), binary::get(in, pending);
  c.solver.indefinite = indefinite != 0, c.remap_pending = pending != 0;
  get_eigen(in, c.solver.u);
  get_eigen(in, c.solver.previous_u);
  std::uint64_t n_terms = 0;
  binary::get(in, n_terms);
  if (n_terms > 1000) in.setstate(std::ios::failbit);
  c.solver.committed.resize(in ? static_cast<std::size_t>(n_terms) : 0);
  for (auto& h : c.solver.committed) binary::get_vector(in, h);
  get_eigen(in, c.solver.velocity);
  binary::get_vector(in, c.solver.scalars);
  binary::get_vector(in, c.solver.evaluation);
  binary::get_vector(in, c.probes);
  std::string record;
  binary::get_string(in, record);
  if (!in) throw InputError("restart: " + path.string() + " is truncated or corrupt");
  try {
    c.record = nlohmann::json::parse(record);
  } catch (const std::exception& e) {
    throw InputError("restart: " + path.string() + ": unreadable record (" + std::string(e.what()) + ")");
  }
  return c;
}

}  // namespace xefg::apps
