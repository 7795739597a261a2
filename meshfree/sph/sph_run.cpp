#include "meshfree/sph/sph_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/checkpoint.hpp"
#include "framework/io/csv_writer.hpp"
#include "framework/io/vtk_output.hpp"
#include "meshfree/sph/particle_field.hpp"
#include "meshfree/sph/sph_system.hpp"

namespace xefg {

namespace {

template <int dim>
std::array<double, 3> padded(const Eigen::Map<const Vec<dim>>& x) {
  std::array<double, 3> p{0.0, 0.0, 0.0};
  for (int k = 0; k < dim; ++k) p[static_cast<std::size_t>(k)] = x[k];
  return p;
}

/// One array per material history variable name (framework/materials/material.hpp: a damage, a
/// compaction EOS's largest compression), in the order first met over the materials; a particle
/// whose material has no variable of that name gets 0.
template <int dim>
void add_history_arrays(VtkGrid& cloud, const ParticleSet<dim>& particles, const SphSystem<dim>& system) {
  if (particles.layout().n_history == 0) return;
  const auto& materials = system.options().materials;
  std::vector<std::string> names;
  std::vector<std::vector<int>> slot(materials.size());  // slot[m][k]: material m's index of names[k]
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const std::vector<std::string> own = materials[m].history_names();
    for (const std::string& n : own)
      if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  for (std::size_t m = 0; m < materials.size(); ++m) {
    const std::vector<std::string> own = materials[m].history_names();
    for (const std::string& n : names) {
      const auto it = std::find(own.begin(), own.end(), n);
      slot[m].push_back(it == own.end() ? -1 : static_cast<int>(it - own.begin()));
    }
  }
  for (std::size_t k = 0; k < names.size(); ++k) {
    VtkDataArray a{names[k], 1, {}};
    a.values.reserve(static_cast<std::size_t>(particles.n()));
    for (Index i = 0; i < particles.n(); ++i) {
      const int at = slot[static_cast<std::size_t>(particles.material(i))][k];
      a.values.push_back(at < 0 ? 0.0 : particles.state().history(i)[static_cast<std::size_t>(at)]);
    }
    cloud.point_data.push_back(std::move(a));
  }
}

/// The solid fields of a particle frame: stress (the ParticleField's 9 components), plastic_strain
/// and material.
template <int dim>
void add_solid_arrays(VtkGrid& cloud, const ParticleSet<dim>& particles, const SphSystem<dim>& system) {
  VtkDataArray stress{"stress", 9, {}}, plastic{"plastic_strain", 1, {}}, material{"material", 1, {}};
  const std::vector<SphQuantity> tensor{SphQuantity::Stress};
  for (Index i = 0; i < particles.n(); ++i) {
    append_sph_values(particles, system, tensor, i, stress.values);
    plastic.values.push_back(particles.state().plastic_strain(i));
    material.values.push_back(particles.material(i));
  }
  cloud.point_data.push_back(std::move(stress));
  cloud.point_data.push_back(std::move(plastic));
  cloud.point_data.push_back(std::move(material));
  add_history_arrays(cloud, particles, system);
}

/// The particle frame: velocity, density, pressure, smoothing_length, kind, neighbours, id (the
/// fluid's arrays, in this order), and with solids the Cauchy stress (9 components, row-major:
/// ParaView's tensor convention), plastic_strain and material.
template <int dim>
void write_particles(const std::filesystem::path& path, const ParticleSet<dim>& particles,
                     const SphSystem<dim>& system) {
  const auto s = particles.state();
  VtkGrid cloud;
  const auto n = static_cast<std::size_t>(particles.n());
  cloud.points.reserve(n);
  VtkDataArray velocity{"velocity", 3, {}}, density{"density", 1, {}}, pressure{"pressure", 1, {}},
      h{"smoothing_length", 1, {}}, kind{"kind", 1, {}}, neighbours{"neighbours", 1, {}}, id{"id", 1, {}};
  for (Index i = 0; i < particles.n(); ++i) {
    cloud.points.push_back(padded<dim>(Eigen::Map<const Vec<dim>>(s.x(i).data())));
    const auto v = padded<dim>(Eigen::Map<const Vec<dim>>(s.v(i).data()));
    velocity.values.insert(velocity.values.end(), v.begin(), v.end());
    density.values.push_back(system.density()[static_cast<std::size_t>(i)]);
    pressure.values.push_back(system.pressure()[static_cast<std::size_t>(i)]);
    h.values.push_back(s.h(i));
    kind.values.push_back(static_cast<double>(particles.kind(i)));
    neighbours.values.push_back(system.neighbours(i));
    id.values.push_back(particles.original_index(i));
  }
  cloud.point_data = {velocity, density, pressure, h, kind, neighbours, id};
  if (particles.layout().n_stress > 0) add_solid_arrays(cloud, particles, system);
  write_vtp(path, cloud);
}

struct Energy {
  double kinetic = 0.0, internal = 0.0, potential = 0.0;
  [[nodiscard]] double total() const { return kinetic + internal + potential; }
};

template <int dim>
Energy energy_of(const ParticleSet<dim>& particles, const SphOptions& options) {
  const auto s = particles.state();
  Energy e;
  for (Index i = 0; i < particles.n(); ++i) {
    const double m = particles.mass(i);
    e.internal += m * s.e(i);
    if (particles.kind(i) == ParticleKind::Boundary) continue;
    e.kinetic += 0.5 * m * s.v(i).squaredNorm();
    for (int k = 0; k < dim; ++k) e.potential -= m * options.gravity[k] * s.x(i)[k];
  }
  return e;
}

/// What a checkpoint holds besides the particle arrays: the time, the counters (cumulative
/// over the run and its restarts) and the integrator's planned step.
struct Checkpoint {
  double t = 0.0;
  long steps = 0, frame = 0;
  double next_output = 0.0, next_track = 0.0, next_step = 0.0;
  double clump_onset = -1.0, last_front = 0.0, mean_neighbours_initial = 0.0;
  double plastic_work = 0.0;  ///< the strength models' dissipation so far, J
  ExplicitStats stats;        ///< the integrators' counts up to the checkpoint
  std::vector<double> state, mass;
  std::vector<ParticleKind> kind;
  std::vector<int> material;
  std::vector<Index> original;
};

constexpr checkpoint::Kind checkpoint_kind{"sph", "an SPH run", "set time.checkpoint_every"};

using binary::put;
using binary::put_array;

/// Two sections of the one checkpoint format (framework/io/checkpoint.hpp): "run" — dim, n,
/// n_stress, the times, the counters — and "particles" — the state, masses, kinds, materials
/// and original indices.
template <int dim>
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c, const ParticleSet<dim>& particles) {
  checkpoint::Writer file(checkpoint_kind);
  file.section("run", [&](std::ostream& out) {
    put(out, static_cast<std::int32_t>(dim));
    put(out, static_cast<std::int64_t>(particles.n()));
    put(out, static_cast<std::int32_t>(particles.layout().n_stress));
    for (const double v : {c.t, c.next_output, c.next_track, c.next_step, c.clump_onset, c.last_front,
                           c.mean_neighbours_initial, c.stats.last_step, c.plastic_work})
      put(out, v);
    for (const long v : {c.steps, c.frame, c.stats.steps, c.stats.rhs_evaluations, c.stats.stability_limited,
                         c.stats.accuracy_limited, c.stats.error_test_failures})
      put(out, static_cast<std::int64_t>(v));
  });
  file.section("particles", [&](std::ostream& out) {
    put_array(out, particles.state_array().data(), particles.state_array().size());
    put_array(out, particles.masses().data(), particles.masses().size());
    put_array(out, particles.kinds().data(), particles.kinds().size());
    for (Index i = 0; i < particles.n(); ++i) put(out, static_cast<std::int32_t>(particles.material(i)));
    for (Index i = 0; i < particles.n(); ++i) put(out, static_cast<std::int32_t>(particles.original_index(i)));
  });
  file.write(path);
}

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

/// Reads a checkpoint written for a particle set like this one, with n_materials materials.
/// InputError naming the file when it is missing, of another set or format version, or corrupt
/// (checksum, lengths, a non-finite state, a kind, material or particle index out of range).
template <int dim>
Checkpoint read_checkpoint(const std::filesystem::path& path, const ParticleSet<dim>& particles,
                           std::size_t n_materials) {
  checkpoint::Reader file(path, checkpoint_kind);
  binary::CheckpointReader in = file.section("run");
  const auto d = in.get<std::int32_t>("the dimension");
  const auto n = in.get<std::int64_t>("the particle count");
  const auto n_stress = in.get<std::int32_t>("the stress width");
  if (d != dim || n != particles.n() || n_stress != particles.layout().n_stress)
    throw InputError("restart: " + path.string() + " is not a checkpoint of this scene's " +
                     std::to_string(particles.n()) + " particles in " + std::to_string(dim) + "D");
  Checkpoint c;
  for (double* v : {&c.t, &c.next_output, &c.next_track, &c.next_step, &c.clump_onset, &c.last_front,
                    &c.mean_neighbours_initial, &c.stats.last_step, &c.plastic_work}) {
    in.get(*v, "a time");
    in.require(!std::isnan(*v), "a time is NaN");
  }
  for (long* v : {&c.steps, &c.frame, &c.stats.steps, &c.stats.rhs_evaluations, &c.stats.stability_limited,
                  &c.stats.accuracy_limited, &c.stats.error_test_failures}) {
    *v = static_cast<long>(in.get<std::int64_t>("a counter"));
    in.require(*v >= 0, "a negative counter");
  }
  in.require(std::isfinite(c.t) && c.t >= 0.0 && std::isfinite(c.next_step) && c.next_step >= 0.0,
             "the time or the planned step is negative or not finite");
  in.expect_end();
  in = file.section("particles");
  const auto count = static_cast<std::size_t>(n);
  c.state = in.get_array<double>(particles.state_array().size(), "the particle state");
  in.require(all_finite(c.state), "a particle's state is not finite");
  c.mass = in.get_array<double>(count, "the masses");
  in.require(std::all_of(c.mass.begin(), c.mass.end(), [](double m) { return std::isfinite(m) && m > 0.0; }),
             "a particle mass is not positive and finite");
  c.kind = in.get_array<ParticleKind>(count, "the particle kinds");
  in.require(std::all_of(c.kind.begin(), c.kind.end(), [](ParticleKind k) { return k <= ParticleKind::Boundary; }),
             "a particle kind is out of range");
  const std::vector<std::int32_t> material = in.get_array<std::int32_t>(count, "the materials");
  in.require(std::all_of(material.begin(), material.end(),
                         [&](std::int32_t m) { return m >= 0 && static_cast<std::size_t>(m) < n_materials; }),
             "a material index lies outside the scene's " + std::to_string(n_materials) + " materials");
  const std::vector<std::int32_t> original = in.get_array<std::int32_t>(count, "the particle indices");
  std::vector<char> seen(count, 0);
  for (const std::int32_t i : original) {
    if (i < 0 || static_cast<std::size_t>(i) >= count || seen[static_cast<std::size_t>(i)])
      in.corrupt("the particle indices are no permutation of 0 ... " + std::to_string(count - 1));
    seen[static_cast<std::size_t>(i)] = 1;
  }
  in.expect_end();
  file.finish();
  c.material.assign(material.begin(), material.end());
  c.original.assign(original.begin(), original.end());
  return c;
}

template <int dim>
void restore_particles(const Checkpoint& c, ParticleSet<dim>& particles) {
  particles.restore(c.state, c.mass, c.kind, c.material, c.original);
}

/// The columns of a CSV file this run wrote (numbers), in header order.
std::vector<std::vector<double>> read_csv_columns(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("restart: " + path.string() + " is missing");
  std::string line;
  std::getline(in, line);
  const auto n = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
  std::vector<std::vector<double>> columns(n);
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t k = 0; k < n && std::getline(row, cell, ','); ++k) columns[k].push_back(std::stod(cell));
  }
  return columns;
}

/// Appends the rows of an earlier run's CSV file to a table with the same columns.
void reload(const std::filesystem::path& path, CsvTable& table) {
  const auto columns = read_csv_columns(path);
  if (columns.size() != table.columns().size())
    throw InputError("restart: " + path.string() + " has other columns than this scene writes");
  for (std::size_t r = 0; r < columns.front().size(); ++r) {
    std::vector<double> row;
    for (const auto& column : columns) row.push_back(column.at(r));
    table.add_row_values(row);
  }
}

/// The first state entry of particle i that is not finite ("" when all are): position,
/// velocity, density, energy, smoothing length, stress, plastic strain or a history variable.
template <int dim>
std::string non_finite_entry(const ParticleSet<dim>& particles, Index i) {
  const auto s = particles.state();
  const StateLayout<dim>& l = particles.layout();
  if (!s.x(i).allFinite()) return "position";
  if (!s.v(i).allFinite()) return "velocity";
  if (!std::isfinite(s.rho(i))) return "density";
  if (!std::isfinite(s.e(i))) return "internal energy";
  if (!std::isfinite(s.h(i))) return "smoothing length";
  for (int k = 0; k < l.n_stress; ++k)
    if (!std::isfinite(s.stress(i)[k])) return "deviatoric stress";
  if (l.n_stress > 0 && !std::isfinite(s.plastic_strain(i))) return "plastic strain";
  for (const double h : s.history(i))
    if (!std::isfinite(h)) return "material history";
  return "";
}

/// The first particle with a non-finite state entry, or −1.
template <int dim>
Index first_non_finite(const ParticleSet<dim>& particles) {
  for (Index i = 0; i < particles.n(); ++i)
    if (!non_finite_entry(particles, i).empty()) return i;
  return -1;
}

/// The integrators' counts of a run so far: those replaced at checkpoints (or saved in the
/// checkpoint a restart continues from) plus the current one's.
ExplicitStats accumulated(const ExplicitStats& earlier, const ExplicitStats& now) {
  ExplicitStats sum = now.steps > 0 ? now : earlier;  // the last and the planned step
  sum.steps = earlier.steps + now.steps, sum.rhs_evaluations = earlier.rhs_evaluations + now.rhs_evaluations;
  sum.stability_limited = earlier.stability_limited + now.stability_limited;
  sum.accuracy_limited = earlier.accuracy_limited + now.accuracy_limited;
  sum.error_test_failures = earlier.error_test_failures + now.error_test_failures;
  return sum;
}

/// count / seconds, or null when no time was measured (a restart with nothing left to do).
nlohmann::json rate(double count, double seconds) {
  return seconds > 0.0 ? nlohmann::json(count / seconds) : nlohmann::json(nullptr);
}

/// A distance that is infinite when there are no pairs: null then.
nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string seconds(double t) {
  std::ostringstream text;
  text << t << " s";
  return text.str();
}

/// The most output frames a run may write (each a .vtp file and a row of every table):
/// more is almost surely a mistaken time.output_interval.
constexpr double max_output_frames = 10000.0;

/// The columns of probes.csv and track.csv.
template <int dim>
std::vector<std::string> probe_columns(const std::vector<SphProbe<dim>>& probes) {
  std::vector<std::string> columns{"t_s"};
  for (const auto& p : probes) columns.push_back(p.name + "_Pa");
  return columns;
}

template <int dim>
std::vector<std::string> step_columns(const SphRunOptions<dim>& run) {
  std::vector<std::string> columns{"t_s",           "step_s", "stable_step_s", "limiting_particle", "limiting_material",
                                   "plastic_work_J"};
  if (run.impact) columns.emplace_back("projectile_velocity_m_s");
  return columns;
}

template <int dim>
std::vector<std::string> track_columns(const SphRunOptions<dim>& run) {
  std::vector<std::string> columns{"t_s"};
  for (const auto& track : run.tracks) {
    for (int k = 0; k < dim; ++k) columns.push_back(track.name + "_" + "xyz"[k] + "_m");
    for (int k = 0; k < dim; ++k) columns.push_back(track.name + "_v" + "xyz"[k] + "_m_s");
  }
  return columns;
}

/// The state the stages of run_sph pass on: the inputs, the system and its integrator, the
/// output tables and series, and the counters and extremes over the run and its restarts.
template <int dim>
struct SphRunState {
  SphRunState(ParticleSet<dim>& p, const SphOptions& o, const SphRunOptions<dim>& r,
              const std::vector<SphProbe<dim>>& pr, const std::filesystem::path& out, bool restarting)
      : particles(p),
        options(o),
        run(r),
        probes(pr),
        out_dir(out),
        write(!out.empty()),
        restart(restarting),
        system(p, o, r.threads),
        probe_table(probe_columns(pr)),
        track_table(track_columns(r)),
        series(out / "particles.pvd"),
        resample_series(out / "resample.pvd"),
        integrator_options(r.integrator) {
    if (!r.impact) return;
    impact.emplace(*r.impact, p, system.spacings());  // the scene's initial state: the face layers
  }
  ParticleSet<dim>& particles;
  const SphOptions& options;
  const SphRunOptions<dim>& run;
  const std::vector<SphProbe<dim>>& probes;
  std::filesystem::path out_dir;
  bool write, restart;
  SphSystem<dim> system;
  Checkpoint saved;  ///< the checkpoint a restart continues from
  CsvTable probe_table, front_table{std::vector<std::string>{"t_s", "x_m"}},
      energy_table{std::vector<std::string>{"t_s", "kinetic_J", "internal_J", "potential_J", "total_J"}}, track_table;
  PvdSeries series, resample_series;
  std::optional<ResampleError> resample_error;  ///< of the last frame (with an exact pressure)
  double resample_error_time = 0.0;
  Energy initial;
  double max_kinetic = 0.0, max_drift = 0.0, io_seconds = 0.0;
  SphDiagnostics first_diagnostics, diagnostics;
  double clump_onset = -1.0, last_front = 0.0;
  int frame = 0;
  std::vector<Index> tracked;  ///< original indices of the tracked particles (−1: a body track)
  std::optional<ImpactMeasures<dim>> impact;
  CsvTable step_table{step_columns(run)};
  double next_track = 0.0;
  double last_output_time = -1.0;
  bool stopped_early = false, output_written = false;
  ExplicitOptions integrator_options;
  bool plastic = false;  ///< a material with a strength model or history: the update after each step
  Vec<dim> wall_impulse = Vec<dim>::Zero();
  long steps = 0;
  double t = 0.0, next_output = 0.0;
  std::unique_ptr<ExplicitIntegrator> stepper;
  ExplicitStats earlier;  ///< the counts of integrators replaced at checkpoints, and of the run a restart continues
  double integrate_seconds = 0.0;
};

void check_output_frames(double end_time, double output_interval) {
  if (const double frames = end_time / output_interval; frames > max_output_frames)
    throw InputError("time.output_interval = " + seconds(output_interval) + " gives about " +
                     std::to_string(std::llround(std::min(frames, 1e18))) +
                     " output frames up to time.end = " + seconds(end_time) + ", more than " +
                     std::to_string(std::lround(max_output_frames)) + "; raise time.output_interval");
}

template <int dim>
void read_restart_checkpoint(SphRunState<dim>& s) {
  s.saved = read_checkpoint(s.out_dir / "checkpoint.bin", s.particles, s.options.materials.size());
  if (s.run.end_time < s.saved.t * (1.0 - 1e-12))
    throw InputError("restart: time.end = " + seconds(s.run.end_time) + " precedes the time t = " + seconds(s.saved.t) +
                     " of the checkpoint " + (s.out_dir / "checkpoint.bin").string() +
                     "; set time.end after it to continue");
  if (s.saved.t >= s.run.end_time * (1.0 - 1e-12))
    std::cerr << "restart: the checkpoint is at time.end = " << seconds(s.run.end_time) << "; nothing to do\n";
}

/// Tracked particles: the moving particle nearest each point now, followed by its original index.
template <int dim>
void find_tracked_particles(SphRunState<dim>& s) {
  for (const auto& track : s.run.tracks) {
    if (track.material >= 0) {  // a body: no particle to follow
      s.tracked.push_back(-1);
      continue;
    }
    Index best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < s.particles.n(); ++i)
      if (s.particles.kind(i) != ParticleKind::Boundary && (s.particles.state().x(i) - track.at).norm() < best_d)
        best_d = (s.particles.state().x(i) - track.at).norm(), best = i;
    s.tracked.push_back(s.particles.original_index(best));
  }
}

template <int dim>
void record_tracks(SphRunState<dim>& s, double t) {
  if (s.tracked.empty()) return;
  std::vector<double> row{t};
  const auto p = s.particles.state();
  for (std::size_t k = 0; k < s.tracked.size(); ++k) {
    if (const int material = s.run.tracks[k].material; material >= 0) {
      double mass = 0.0;
      Vec<dim> x = Vec<dim>::Zero(), v = Vec<dim>::Zero();
      for (Index i = 0; i < s.particles.n(); ++i)
        if (s.particles.material(i) == material && s.particles.kind(i) != ParticleKind::Boundary)
          mass += s.particles.mass(i), x += s.particles.mass(i) * p.x(i), v += s.particles.mass(i) * p.v(i);
      if (mass > 0.0) x /= mass, v /= mass;
      for (int c = 0; c < dim; ++c) row.push_back(x[c]);
      for (int c = 0; c < dim; ++c) row.push_back(v[c]);
      continue;
    }
    for (Index i = 0; i < s.particles.n(); ++i)
      if (s.particles.original_index(i) == s.tracked[k]) {
        for (int c = 0; c < dim; ++c) row.push_back(p.x(i)[c]);
        for (int c = 0; c < dim; ++c) row.push_back(p.v(i)[c]);
        break;
      }
  }
  s.track_table.add_row_values(row);
  s.next_track = t + s.run.track_interval;
}

/// At every track time: the stable-step history (steps.csv: the step taken, the stable step and
/// the particle and material that limit it) and with an impact the projectile's velocity.
template <int dim>
void record_step_history(SphRunState<dim>& s, double t) {
  const Index limiting = s.system.limiting_particle();
  const bool known = limiting >= 0 && limiting < s.particles.n();
  std::vector<double> row{t,
                          s.stepper ? s.stepper->stats().last_step : 0.0,
                          s.system.last_stable_step(),
                          known ? static_cast<double>(s.particles.original_index(limiting)) : -1.0,
                          known ? static_cast<double>(s.particles.material(limiting)) : -1.0,
                          s.system.plastic_work()};
  if (s.impact) {
    s.impact->note_contact_distance(s.system.min_distance_between(s.run.impact->projectile, s.run.impact->target));
    row.push_back(s.impact->sample(t, s.particles));
  }
  s.step_table.add_row_values(row);
}

/// The frames before a restart's checkpoint in a .pvd series: prefix<k>.ext at energy.csv's
/// times (one row per frame); only_existing: those whose file exists (a restart may add the
/// resample grid).
template <int dim>
void restore_series(const SphRunState<dim>& s, PvdSeries& series, const std::string& prefix, const std::string& ext,
                    bool only_existing) {
  const auto frame_times = read_csv_columns(s.out_dir / "energy.csv").at(0);
  for (int k = 0; k < s.frame && k < static_cast<int>(frame_times.size()); ++k)
    if (const auto file = s.out_dir / (prefix + std::to_string(k) + ext);
        !only_existing || std::filesystem::exists(file))
      series.add(frame_times[static_cast<std::size_t>(k)], file);
}

/// A restart: the particle state, the tables so far, the counters and the energy extremes of
/// the checkpoint, and the .pvd series of the frames written before it.
template <int dim>
void restore_from_checkpoint(SphRunState<dim>& s) {
  const Checkpoint& saved = s.saved;
  restore_particles(saved, s.particles);
  reload(s.out_dir / "energy.csv", s.energy_table);
  if (!s.probes.empty()) reload(s.out_dir / "probes.csv", s.probe_table);
  if (s.run.front.enabled) reload(s.out_dir / "front.csv", s.front_table);
  if (!s.tracked.empty()) reload(s.out_dir / "track.csv", s.track_table);
  reload(s.out_dir / "steps.csv", s.step_table);
  s.system.set_plastic_work(saved.plastic_work);
  if (s.impact) {  // the projectile's velocity history so far
    const auto columns = read_csv_columns(s.out_dir / "steps.csv");
    for (std::size_t r = 0; r < columns.front().size(); ++r)
      s.impact->add_sample(columns.front()[r], columns.back()[r]);
  }
  s.next_track = saved.next_track;
  s.t = saved.t, s.steps = saved.steps, s.frame = static_cast<int>(saved.frame), s.next_output = saved.next_output;
  s.integrator_options.initial_step = saved.next_step;
  s.clump_onset = saved.clump_onset, s.last_front = saved.last_front;
  s.first_diagnostics.mean_neighbours = saved.mean_neighbours_initial;
  if (s.energy_table.n_rows() > 0) {
    const auto energy = read_csv_columns(s.out_dir / "energy.csv");
    s.last_output_time = energy.at(0).back();  // one row per frame
    s.initial = {energy.at(1).front(), energy.at(2).front(), energy.at(3).front()};
    for (std::size_t k = 0; k < energy.at(0).size(); ++k) {
      s.max_kinetic = std::max(s.max_kinetic, energy.at(1)[k]);
      s.max_drift = std::max(s.max_drift, std::abs(energy.at(4)[k] - s.initial.total()));
    }
  }
  if (s.run.vtk) restore_series(s, s.series, "particles_", ".vtp", false);
  if (s.run.resample) restore_series(s, s.resample_series, "resample_", ".vtu", true);
}

/// The probe pressures at t (the fluid particles' pressure as a ParticleField; NaN where dry).
template <int dim>
void add_probe_row(SphRunState<dim>& s, double t) {
  const auto field = particle_field(s.particles, s.system, ParticleSelection{}, {SphQuantity::Pressure});
  typename ParticleField<dim>::Scratch scratch;
  std::vector<double> row{t};
  for (const auto& probe : s.probes)
    row.push_back(field && field->evaluate(probe.at, scratch) ? scratch.values[0]
                                                              : std::numeric_limits<double>::quiet_NaN());
  s.probe_table.add_row_values(row);
}

/// The quantities resampled on the grid: pressure, density, velocity, and the stress when the
/// selected material is a solid.
template <int dim>
std::vector<SphQuantity> resampled_quantities(const SphRunState<dim>& s) {
  std::vector<SphQuantity> q{SphQuantity::Pressure, SphQuantity::Density, SphQuantity::Velocity};
  const int m = s.run.resample->particles.material;
  if (m >= 0 && s.options.materials.at(static_cast<std::size_t>(m)).is_solid()) q.push_back(SphQuantity::Stress);
  return q;
}

/// The fields on the resample grid at t (resample_<frame>.vtu) and, with an exact pressure,
/// the error of this frame (summary.json reports the last frame's).
template <int dim>
void resample_frame(SphRunState<dim>& s, double t) {
  const std::vector<SphQuantity> quantities = resampled_quantities(s);
  std::vector<ParticleQuantity> named;
  for (const SphQuantity q : quantities) named.push_back(sph_quantity<dim>(q));
  const auto field = particle_field(s.particles, s.system, s.run.resample->particles, quantities);
  const VtkGrid grid = resample(field.get(), named, *s.run.resample);
  if (s.run.exact_pressure) {
    s.resample_error = resample_error(grid, "pressure", *s.run.exact_pressure);
    s.resample_error_time = t;
  }
  if (!s.write) return;
  const auto file = s.out_dir / ("resample_" + std::to_string(s.frame) + ".vtu");
  write_vtu(file, grid);
  s.resample_series.add(t, file);
  s.resample_series.write();
}

/// The surge front at t (FrontOptions).
template <int dim>
void add_front_row(SphRunState<dim>& s, double t) {
  const auto state = s.particles.state();
  double front = -std::numeric_limits<double>::infinity();
  for (Index i = 0; i < s.particles.n(); ++i)
    if (s.particles.kind(i) == ParticleKind::Fluid && state.x(i)[1] <= s.run.front.y_max &&
        s.system.neighbours(i) >= s.run.front.min_neighbours)
      front = std::max(front, state.x(i)[0]);
  s.front_table.add_row_values({t, front});
  s.last_front = front;
}

template <int dim>
void write_tables(const SphRunState<dim>& s) {
  s.energy_table.write(s.out_dir / "energy.csv");
  if (!s.probes.empty()) s.probe_table.write(s.out_dir / "probes.csv");
  if (s.run.front.enabled) s.front_table.write(s.out_dir / "front.csv");
  if (!s.tracked.empty()) s.track_table.write(s.out_dir / "track.csv");
  s.step_table.write(s.out_dir / "steps.csv");
}

/// An overflowed velocity or position gives finite particles but an infinite energy: no
/// result to trust (the frame and the tables that show it are written).
void check_energy_finite(const Energy& e, double t) {
  std::string non_finite;
  for (const auto& [name, value] :
       {std::pair{"kinetic", e.kinetic}, std::pair{"internal", e.internal}, std::pair{"potential", e.potential}})
    if (!std::isfinite(value)) non_finite += (non_finite.empty() ? "" : ", ") + std::string(name);
  if (!non_finite.empty())
    throw NumericalError("SPH: the " + non_finite + " energy is not finite at t = " + seconds(t) +
                         " (energy.csv): a velocity or position overflowed");
}

/// One output frame at t: the diagnostics, the energy balance, the probes, the front, the .vtp
/// file and the tables.
template <int dim>
void write_output_frame(SphRunState<dim>& s, double t) {
  Stopwatch io;
  s.last_output_time = t, s.output_written = true;
  s.diagnostics = s.system.update_derived();
  if (s.frame == 0) s.first_diagnostics = s.diagnostics;
  if (s.diagnostics.clumped_pairs > 0 && s.clump_onset < 0.0) s.clump_onset = t;
  const Energy e = energy_of(s.particles, s.options);
  s.max_kinetic = std::max(s.max_kinetic, e.kinetic);
  s.max_drift = std::max(s.max_drift, std::abs(e.total() - s.initial.total()));
  s.energy_table.add_row_values({t, e.kinetic, e.internal, e.potential, e.total()});
  if (!s.probes.empty()) add_probe_row(s, t);
  if (s.run.front.enabled) add_front_row(s, t);
  if (s.run.resample) resample_frame(s, t);
  if (s.write) {
    if (s.run.vtk) {
      const auto file = s.out_dir / ("particles_" + std::to_string(s.frame) + ".vtp");
      write_particles(file, s.particles, s.system);
      s.series.add(t, file);
      s.series.write();
    }
    write_tables(s);
  }
  ++s.frame;
  s.io_seconds += io.elapsed();
  check_energy_finite(e, t);
}

/// checkpoint.bin and the tables at the current step. A checkpoint restarts the integrator
/// from the saved state in this run as in a restarted one (a fresh ERKStep with the planned
/// step, or the leapfrog's first evaluation) and rebuilds the neighbour list, so the two
/// continue bit for bit.
template <int dim>
void save_checkpoint(SphRunState<dim>& s, bool restart_integrator) {
  const ExplicitStats now = s.stepper->stats();
  Checkpoint c;
  c.t = s.t, c.steps = s.steps, c.frame = s.frame, c.next_output = s.next_output, c.next_track = s.next_track;
  // The step planned next: the integrator's, or, before its first step, the one it was given.
  c.next_step = now.steps == 0        ? s.integrator_options.initial_step
                : now.next_step > 0.0 ? now.next_step
                                      : now.last_step;
  c.clump_onset = s.clump_onset, c.last_front = s.last_front;
  c.mean_neighbours_initial = s.first_diagnostics.mean_neighbours;
  c.plastic_work = s.system.plastic_work();
  c.stats = accumulated(s.earlier, now);
  if (s.write) {
    write_tables(s);
    write_checkpoint(s.out_dir / "checkpoint.bin", c, s.particles);
  }
  if (restart_integrator) {
    s.earlier = c.stats;
    s.system.invalidate_neighbours();
    s.integrator_options.initial_step = c.next_step;
    s.stepper = make_explicit_integrator(s.system, s.particles.state_array(), s.t, s.integrator_options);
  }
}

/// One integrator step towards t_stop; a failing step writes the last finite state first.
template <int dim>
void advance_one_step(SphRunState<dim>& s, double t_stop) {
  Stopwatch clock;
  try {
    s.t = s.stepper->step(t_stop);
  } catch (const NumericalError& e) {
    write_output_frame(s, s.t);
    throw NumericalError(std::string(e.what()) + " at step " + std::to_string(s.steps + 1) +
                         ", t = " + std::to_string(s.t) + " s (last finite state written)");
  }
  ++s.steps;
  s.integrate_seconds += clock.elapsed();
}

/// NumericalError when the step broke a limit: a fixed step above the stable one, a
/// non-finite particle, a moving particle outside the domain (that state written first).
template <int dim>
void check_step(SphRunState<dim>& s) {
  const SphRunOptions<dim>& run = s.run;
  // The stable step of the evaluations of this step (step 1 included: there is none before it).
  if (run.integrator.fixed_step > 0.0 && run.integrator.fixed_step > s.system.last_stable_step())
    throw NumericalError("SPH: time.step = " + seconds(run.integrator.fixed_step) + " exceeds the stable step " +
                         seconds(s.system.last_stable_step()) + " (CFL and force limits) set by particle " +
                         std::to_string(s.particles.original_index(s.system.limiting_particle())) + " at step " +
                         std::to_string(s.steps) + ", t = " + seconds(s.t) +
                         "; lower time.step or leave it 0 (the stable step)");
  if (const Index bad = first_non_finite(s.particles); bad >= 0) {
    const auto material = static_cast<std::size_t>(s.particles.material(bad));
    const std::string& name = s.options.materials[material].name;
    throw NumericalError("SPH: particle " + std::to_string(s.particles.original_index(bad)) + " (material " +
                         std::to_string(material) + (name.empty() ? "" : " '" + name + "'") + ") has a non-finite " +
                         non_finite_entry(s.particles, bad) + " at step " + std::to_string(s.steps) +
                         ", t = " + std::to_string(s.t) + " s (output up to the previous frame is written" +
                         (s.run.checkpoint_every > 0 ? "; the last checkpoint.bin is the last finite state" : "") +
                         ")");
  }
  if (!run.bounded) return;
  for (Index i = 0; i < s.particles.n(); ++i) {
    const Vec<dim> x = s.particles.state().x(i);
    if (s.particles.kind(i) == ParticleKind::Boundary ||
        ((x.array() >= run.domain_lo.array()).all() && (x.array() <= run.domain_hi.array()).all()))
      continue;
    write_output_frame(s, s.t);
    std::ostringstream where;
    where << x.transpose();
    throw NumericalError("SPH: particle " + std::to_string(s.particles.original_index(i)) +
                         " left the domain at step " + std::to_string(s.steps) + ", t = " + std::to_string(s.t) +
                         " s, at x = (" + where.str() + ") m (this state is written as the last frame)");
  }
}

/// After the step: the projections (plastic return, wall contact: ARKODE must see the
/// projected state; the leapfrog reads it anyway), the tracks, the reordering by cell.
template <int dim>
void finish_step(SphRunState<dim>& s) {
  bool projected = s.plastic && s.system.update_materials(s.stepper->stats().last_step) > 0;
  projected = s.system.enforce_walls(s.wall_impulse) > 0 || projected;
  if (projected && s.run.integrator.method != ExplicitMethod::Leapfrog) s.stepper->reset(s.t);
  if (s.t >= s.next_track) record_step_history(s, s.t), record_tracks(s, s.t);
  if (s.run.reorder_every > 0 && s.steps % s.run.reorder_every == 0) {
    s.system.reorder_by_cell();
    s.stepper->reset(s.t);
  }
}

/// At an output time: the frame, the smoothing-length stop, the progress line.
template <int dim>
void write_output_if_due(SphRunState<dim>& s, double t_stop, const Stopwatch& step_clock, double t_begin,
                         bool progress) {
  if (!(s.t >= t_stop * (1.0 - 1e-12) && t_stop == s.next_output)) return;
  write_output_frame(s, s.t);
  s.next_output += s.run.output_interval;
  if (s.run.stop_at_h_limit && s.diagnostics.at_h_limit > 0)
    throw NumericalError("SPH: particle " + std::to_string(s.particles.original_index(s.diagnostics.first_at_h_limit)) +
                         " reached the smoothing-length bound (HMIN or HMAX) by step " + std::to_string(s.steps) +
                         ", t = " + std::to_string(s.t) + " s; " + std::to_string(s.diagnostics.at_h_limit) +
                         " particles are at a bound");
  if (progress) {
    const double elapsed = step_clock.elapsed();
    std::cerr << "sph: step " << s.steps << ", t = " << s.t << " s of " << s.run.end_time
              << " s, dt = " << s.stepper->stats().last_step << " s, ETA "
              << elapsed / (s.t - t_begin) * (s.run.end_time - s.t) << " s\n";
  }
}

/// The steps to time.end (or max_steps), checkpoints when due; a numerical failure leaves a
/// checkpoint of the last finite state. Then the last frame.
template <int dim>
void step_to_end(SphRunState<dim>& s, bool progress) {
  Stopwatch step_clock;
  const double t_begin = s.t;  // a restart's first time, for the ETA
  try {
    while (s.t < s.run.end_time * (1.0 - 1e-12)) {
      const double t_stop = std::min(s.next_output, s.run.end_time);
      advance_one_step(s, t_stop);
      check_step(s);
      finish_step(s);
      write_output_if_due(s, t_stop, step_clock, t_begin, progress);
      if (s.run.checkpoint_every > 0 && s.steps % s.run.checkpoint_every == 0) save_checkpoint(s, true);
      if (s.run.max_steps > 0 && s.steps >= s.run.max_steps) {
        s.stopped_early = true;
        break;
      }
    }
  } catch (const NumericalError& e) {
    // Keep what the run reached: a finite state becomes the checkpoint to continue from.
    if (!s.write || first_non_finite(s.particles) >= 0) throw;
    save_checkpoint(s, false);
    throw NumericalError(std::string(e.what()) + " (checkpoint written at t = " + std::to_string(s.t) +
                         " s: xefg run --restart " + s.out_dir.string() + " --set ...)");
  }
  if (!s.stopped_early) {
    if (s.t != s.last_output_time) write_output_frame(s, s.t);
    if (s.run.checkpoint_every > 0) save_checkpoint(s, false);
  }
  if (!s.output_written) s.diagnostics = s.system.update_derived();  // a restart that wrote no frame
}

/// No pairs (a single particle, distant blocks): no closest pair, null.
template <int dim>
nlohmann::json diagnostics_summary(const SphRunState<dim>& s) {
  const SphDiagnostics& d = s.diagnostics;
  return {{"min_pair_distance_m", finite_or_null(d.min_pair_distance)},
          {"min_pair_distance_over_d0", finite_or_null(d.min_pair_distance / s.options.spacing)},
          {"clumped_pairs", d.clumped_pairs},
          {"clumping_onset_s", s.clump_onset},
          {"mean_neighbours_initial", s.first_diagnostics.mean_neighbours},
          {"mean_neighbours", d.mean_neighbours},
          {"min_neighbours", d.min_neighbours},
          {"particles_at_h_limit", d.at_h_limit}};
}

/// The pressure error of the last resampled frame; null norms when no node was covered.
nlohmann::json resample_error_summary(const ResampleError& e, double t) {
  return {{"t_s", t},
          {"covered_points", e.covered},
          {"pressure_l2_rel", finite_or_null(e.l2_rel)},
          {"pressure_max_rel", finite_or_null(e.max_rel)}};
}

template <int dim>
nlohmann::json summarise(const SphRunState<dim>& s, const Stopwatch& total_clock) {
  const ExplicitStats stats = accumulated(s.earlier, s.stepper->stats());
  const SphTimings& timing = s.system.timings();
  const double n = s.particles.n();
  nlohmann::json summary;
  summary["particles"] = s.particles.n();
  summary["fluid_particles"] = s.particles.count(ParticleKind::Fluid);
  summary["boundary_particles"] = s.particles.count(ParticleKind::Boundary);
  summary["steps"] = s.steps;
  summary["threads"] = s.system.threads();
  summary["end_time_s"] = s.t;
  summary["rhs_evaluations"] = stats.rhs_evaluations;
  summary["steps_stability_limited"] = stats.stability_limited;
  summary["steps_accuracy_limited"] = stats.accuracy_limited;
  summary["error_test_failures"] = stats.error_test_failures;
  summary["last_step_s"] = stats.last_step;
  // Rates of this run's own work (a restart's: the continuation's), null when it did none.
  summary["particle_steps_per_s"] =
      rate(n * static_cast<double>(s.steps - (s.restart ? s.saved.steps : 0)), s.integrate_seconds);
  summary["particle_evaluations_per_s"] = rate(n * static_cast<double>(timing.evaluations), s.integrate_seconds);
  summary["pair_interactions_per_s"] = rate(timing.pair_interactions, timing.pair_loop);
  summary["pairs_per_particle"] = timing.pair_interactions / (n * std::max<long>(1, timing.evaluations));
  summary["bytes_per_particle"] = s.system.bytes_per_particle();
  summary["energy_drift_rel"] = s.max_drift / std::max(s.max_kinetic, std::numeric_limits<double>::min());
  summary["plastic_work_J"] = s.system.plastic_work();
  summary["fragments"] = s.system.count_fragments(s.run.fragment_link);
  if (!s.options.walls.empty())
    summary["wall_impulse_Ns"] = std::vector<double>(s.wall_impulse.data(), s.wall_impulse.data() + dim);
  summary["diagnostics"] = diagnostics_summary(s);
  if (s.run.front.enabled) summary["front_final_m"] = s.last_front;
  if (s.resample_error) summary["resample_error"] = resample_error_summary(*s.resample_error, s.resample_error_time);
  if (s.impact) summary["impact"] = s.impact->summary(s.particles, s.system.density());
  summary["timings"] = {
      {"neighbour_search_s", timing.neighbour_search},
      {"particle_pass_s", timing.particle_pass},
      {"pair_loop_s", timing.pair_loop},
      {"integrator_other_s", s.integrate_seconds - timing.neighbour_search - timing.particle_pass - timing.pair_loop},
      {"output_s", s.io_seconds},
      {"total_s", total_clock.elapsed()},
      {"peak_rss_mb", peak_rss_mb()}};
  return summary;
}

}  // namespace

template <int dim>
nlohmann::json run_sph(ParticleSet<dim>& particles, const SphOptions& options, const SphRunOptions<dim>& run,
                       const std::vector<SphProbe<dim>>& probes, const std::filesystem::path& out_dir, bool progress,
                       bool restart) {
  Stopwatch total_clock;
  check_output_frames(run.end_time, run.output_interval);
  SphRunState<dim> s(particles, options, run, probes, out_dir, restart);
  s.system.reorder_by_cell();
  if (restart) read_restart_checkpoint(s);
  s.initial = energy_of(particles, options);
  s.max_kinetic = s.initial.kinetic;
  find_tracked_particles(s);
  s.next_output = run.output_interval;
  if (restart)
    restore_from_checkpoint(s);
  else
    record_step_history(s, 0.0), record_tracks(s, 0.0);
  s.plastic = s.system.has_material_updates();
  s.stepper = make_explicit_integrator(s.system, particles.state_array(), s.t, s.integrator_options);
  if (restart) s.earlier = s.saved.stats;
  if (!restart) write_output_frame(s, 0.0);
  step_to_end(s, progress);
  return summarise(s, total_clock);
}

template nlohmann::json run_sph<2>(ParticleSet<2>&, const SphOptions&, const SphRunOptions<2>&,
                                   const std::vector<SphProbe<2>>&, const std::filesystem::path&, bool, bool);
template nlohmann::json run_sph<3>(ParticleSet<3>&, const SphOptions&, const SphRunOptions<3>&,
                                   const std::vector<SphProbe<3>>&, const std::filesystem::path&, bool, bool);

}  // namespace xefg
