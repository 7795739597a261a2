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
#include "meshfree/sph/kernel_interpolant.hpp"
#include "meshfree/sph/sph_system.hpp"

namespace xefg {

namespace {

template <int dim>
std::array<double, 3> padded(const Eigen::Map<const Vec<dim>>& x) {
  std::array<double, 3> p{0.0, 0.0, 0.0};
  for (int k = 0; k < dim; ++k) p[static_cast<std::size_t>(k)] = x[k];
  return p;
}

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
  ExplicitStats stats;  ///< the integrators' counts up to the checkpoint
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
                           c.mean_neighbours_initial, c.stats.last_step})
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
                    &c.mean_neighbours_initial, &c.stats.last_step}) {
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

/// The first particle with a non-finite state entry, or −1.
template <int dim>
Index first_non_finite(const ParticleSet<dim>& particles) {
  const auto s = particles.state();
  for (Index i = 0; i < particles.n(); ++i) {
    bool ok = s.x(i).allFinite() && s.v(i).allFinite() && std::isfinite(s.rho(i)) && std::isfinite(s.e(i)) &&
              std::isfinite(s.h(i));
    if (!ok) return i;
  }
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

}  // namespace

template <int dim>
nlohmann::json run_sph(ParticleSet<dim>& particles, const SphOptions& options, const SphRunOptions<dim>& run,
                       const std::vector<SphProbe<dim>>& probes, const std::filesystem::path& out_dir, bool progress,
                       bool restart) {
  Stopwatch total_clock;
  if (const double frames = run.end_time / run.output_interval; frames > max_output_frames)
    throw InputError("time.output_interval = " + seconds(run.output_interval) + " gives about " +
                     std::to_string(std::llround(std::min(frames, 1e18))) +
                     " output frames up to time.end = " + seconds(run.end_time) + ", more than " +
                     std::to_string(std::lround(max_output_frames)) + "; raise time.output_interval");
  SphSystem<dim> system(particles, options, run.threads);
  system.reorder_by_cell();
  Checkpoint saved;
  if (restart) {
    saved = read_checkpoint(out_dir / "checkpoint.bin", particles, options.materials.size());
    if (run.end_time < saved.t * (1.0 - 1e-12))
      throw InputError("restart: time.end = " + seconds(run.end_time) + " precedes the time t = " + seconds(saved.t) +
                       " of the checkpoint " + (out_dir / "checkpoint.bin").string() +
                       "; set time.end after it to continue");
    if (saved.t >= run.end_time * (1.0 - 1e-12))
      std::cerr << "restart: the checkpoint is at time.end = " << seconds(run.end_time) << "; nothing to do\n";
  }

  std::vector<std::string> probe_columns{"t_s"};
  for (const auto& p : probes) probe_columns.push_back(p.name + "_Pa");
  CsvTable probe_table(probe_columns), front_table({"t_s", "x_m"}),
      energy_table({"t_s", "kinetic_J", "internal_J", "potential_J", "total_J"});
  PvdSeries series(out_dir / "particles.pvd");
  const bool write = !out_dir.empty();
  Energy initial = energy_of(particles, options);
  double max_kinetic = initial.kinetic, max_drift = 0.0, io_seconds = 0.0;
  SphDiagnostics first_diagnostics, diagnostics;
  double clump_onset = -1.0, last_front = 0.0;
  int frame = 0;

  // Tracked particles: the moving particle nearest each point now, followed by its original index.
  std::vector<Index> tracked;
  std::vector<std::string> track_columns{"t_s"};
  for (const auto& track : run.tracks) {
    Index best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < particles.n(); ++i)
      if (particles.kind(i) != ParticleKind::Boundary && (particles.state().x(i) - track.at).norm() < best_d)
        best_d = (particles.state().x(i) - track.at).norm(), best = i;
    tracked.push_back(particles.original_index(best));
    for (int k = 0; k < dim; ++k) track_columns.push_back(track.name + "_" + "xyz"[k] + "_m");
    for (int k = 0; k < dim; ++k) track_columns.push_back(track.name + "_v" + "xyz"[k] + "_m_s");
  }
  CsvTable track_table(track_columns);
  double next_track = 0.0;
  auto record_tracks = [&](double t) {
    if (tracked.empty()) return;
    std::vector<double> row{t};
    const auto s = particles.state();
    for (const Index original : tracked)
      for (Index i = 0; i < particles.n(); ++i)
        if (particles.original_index(i) == original) {
          for (int k = 0; k < dim; ++k) row.push_back(s.x(i)[k]);
          for (int k = 0; k < dim; ++k) row.push_back(s.v(i)[k]);
          break;
        }
    track_table.add_row_values(row);
    next_track = t + run.track_interval;
  };
  if (restart) {
    // The run's tables so far, the particle state and counters of the checkpoint.
    restore_particles(saved, particles);
    reload(out_dir / "energy.csv", energy_table);
    if (!probes.empty()) reload(out_dir / "probes.csv", probe_table);
    if (run.front.enabled) reload(out_dir / "front.csv", front_table);
    if (!tracked.empty()) reload(out_dir / "track.csv", track_table);
    next_track = saved.next_track;
  } else {
    record_tracks(0.0);
  }

  double last_output_time = -1.0;
  bool stopped_early = false, output_written = false;
  auto output = [&](double t) {
    Stopwatch io;
    last_output_time = t, output_written = true;
    diagnostics = system.update_derived();
    if (frame == 0) first_diagnostics = diagnostics;
    if (diagnostics.clumped_pairs > 0 && clump_onset < 0.0) clump_onset = t;
    const Energy e = energy_of(particles, options);
    max_kinetic = std::max(max_kinetic, e.kinetic);
    max_drift = std::max(max_drift, std::abs(e.total() - initial.total()));
    energy_table.add_row_values({t, e.kinetic, e.internal, e.potential, e.total()});
    const auto s = particles.state();
    if (!probes.empty()) {
      std::vector<Vec<dim>> points;
      std::vector<double> volumes, h, p;
      for (Index i = 0; i < particles.n(); ++i) {
        if (particles.kind(i) != ParticleKind::Fluid) continue;
        points.emplace_back(s.x(i));
        volumes.push_back(particles.mass(i) / system.density()[static_cast<std::size_t>(i)]);
        h.push_back(s.h(i));
        p.push_back(system.pressure()[static_cast<std::size_t>(i)]);
      }
      const KernelInterpolant<dim> field(points, volumes, h, options.kernel);
      ShapeSet<dim> shape;
      std::vector<double> row{t};
      for (const auto& probe : probes) {
        double value = std::numeric_limits<double>::quiet_NaN();
        try {
          field.evaluate(probe.at, {}, shape);
          value = 0.0;
          for (int k = 0; k < shape.size(); ++k)
            value += shape.values[static_cast<std::size_t>(k)] *
                     p[static_cast<std::size_t>(shape.ids[static_cast<std::size_t>(k)])];
        } catch (const NumericalError&) {
          // the probe is dry: NaN in the table
        }
        row.push_back(value);
      }
      probe_table.add_row_values(row);
    }
    if (run.front.enabled) {
      double front = -std::numeric_limits<double>::infinity();
      for (Index i = 0; i < particles.n(); ++i)
        if (particles.kind(i) == ParticleKind::Fluid && s.x(i)[1] <= run.front.y_max &&
            system.neighbours(i) >= run.front.min_neighbours)
          front = std::max(front, s.x(i)[0]);
      front_table.add_row_values({t, front});
      last_front = front;
    }
    if (write) {
      if (run.vtk) {
        const auto file = out_dir / ("particles_" + std::to_string(frame) + ".vtp");
        write_particles(file, particles, system);
        series.add(t, file);
        series.write();
      }
      energy_table.write(out_dir / "energy.csv");
      if (!probes.empty()) probe_table.write(out_dir / "probes.csv");
      if (run.front.enabled) front_table.write(out_dir / "front.csv");
      if (!tracked.empty()) track_table.write(out_dir / "track.csv");
    }
    ++frame;
    io_seconds += io.elapsed();
    // An overflowed velocity or position gives finite particles but an infinite energy: no
    // result to trust (the frame and the tables that show it are written).
    std::string non_finite;
    for (const auto& [name, value] :
         {std::pair{"kinetic", e.kinetic}, std::pair{"internal", e.internal}, std::pair{"potential", e.potential}})
      if (!std::isfinite(value)) non_finite += (non_finite.empty() ? "" : ", ") + std::string(name);
    if (!non_finite.empty())
      throw NumericalError("SPH: the " + non_finite + " energy is not finite at t = " + seconds(t) +
                           " (energy.csv): a velocity or position overflowed");
  };

  ExplicitOptions integrator_options = run.integrator;
  const bool plastic = system.has_plasticity();
  Vec<dim> wall_impulse = Vec<dim>::Zero();
  long steps = 0;
  double t = 0.0, next_output = run.output_interval;
  if (restart) {
    t = saved.t, steps = saved.steps, frame = static_cast<int>(saved.frame), next_output = saved.next_output;
    integrator_options.initial_step = saved.next_step;
    clump_onset = saved.clump_onset, last_front = saved.last_front;
    first_diagnostics.mean_neighbours = saved.mean_neighbours_initial;
    const auto& rows = energy_table;
    if (rows.n_rows() > 0) {
      const auto energy = read_csv_columns(out_dir / "energy.csv");
      last_output_time = energy.at(0).back();  // one row per frame
      initial = {energy.at(1).front(), energy.at(2).front(), energy.at(3).front()};
      for (std::size_t k = 0; k < energy.at(0).size(); ++k) {
        max_kinetic = std::max(max_kinetic, energy.at(1)[k]);
        max_drift = std::max(max_drift, std::abs(energy.at(4)[k] - initial.total()));
      }
    }
    if (run.vtk) {
      const auto frame_times = read_csv_columns(out_dir / "energy.csv").at(0);  // one row per frame
      for (int k = 0; k < frame && k < static_cast<int>(frame_times.size()); ++k)
        series.add(frame_times[static_cast<std::size_t>(k)], out_dir / ("particles_" + std::to_string(k) + ".vtp"));
    }
  }
  auto stepper = make_explicit_integrator(system, particles.state_array(), t, integrator_options);
  /// The counts of integrators replaced at checkpoints, and of the run a restart continues.
  ExplicitStats earlier = restart ? saved.stats : ExplicitStats{};
  if (!restart) output(0.0);
  // A checkpoint restarts the integrator from the saved state in this run as in a restarted
  // one (a fresh ERKStep with the planned step, or the leapfrog's first evaluation) and
  // rebuilds the neighbour list, so the two continue bit for bit.
  auto checkpoint = [&](bool restart_integrator) {
    const ExplicitStats now = stepper->stats();
    Checkpoint c;
    c.t = t, c.steps = steps, c.frame = frame, c.next_output = next_output, c.next_track = next_track;
    // The step planned next: the integrator's, or, before its first step, the one it was given.
    c.next_step = now.steps == 0        ? integrator_options.initial_step
                  : now.next_step > 0.0 ? now.next_step
                                        : now.last_step;
    c.clump_onset = clump_onset, c.last_front = last_front;
    c.mean_neighbours_initial = first_diagnostics.mean_neighbours;
    c.stats = accumulated(earlier, now);
    if (write) {
      energy_table.write(out_dir / "energy.csv");
      if (!probes.empty()) probe_table.write(out_dir / "probes.csv");
      if (run.front.enabled) front_table.write(out_dir / "front.csv");
      if (!tracked.empty()) track_table.write(out_dir / "track.csv");
      write_checkpoint(out_dir / "checkpoint.bin", c, particles);
    }
    if (restart_integrator) {
      earlier = c.stats;
      system.invalidate_neighbours();
      integrator_options.initial_step = c.next_step;
      stepper = make_explicit_integrator(system, particles.state_array(), t, integrator_options);
    }
  };
  Stopwatch step_clock;
  const double t_begin = t;  // a restart's first time, for the ETA
  double integrate_seconds = 0.0;
  try {
    while (t < run.end_time * (1.0 - 1e-12)) {
      Stopwatch s;
      const double t_stop = std::min(next_output, run.end_time);
      try {
        t = stepper->step(t_stop);
      } catch (const NumericalError& e) {
        output(t);
        throw NumericalError(std::string(e.what()) + " at step " + std::to_string(steps + 1) +
                             ", t = " + std::to_string(t) + " s (last finite state written)");
      }
      ++steps;
      integrate_seconds += s.elapsed();
      // The stable step of the evaluations of this step (step 1 included: there is none before it).
      if (run.integrator.fixed_step > 0.0 && run.integrator.fixed_step > system.last_stable_step())
        throw NumericalError("SPH: time.step = " + seconds(run.integrator.fixed_step) + " exceeds the stable step " +
                             seconds(system.last_stable_step()) + " (CFL and force limits) set by particle " +
                             std::to_string(particles.original_index(system.limiting_particle())) + " at step " +
                             std::to_string(steps) + ", t = " + seconds(t) +
                             "; lower time.step or leave it 0 (the stable step)");
      if (const Index bad = first_non_finite(particles); bad >= 0)
        throw NumericalError("SPH: particle " + std::to_string(particles.original_index(bad)) +
                             " has a non-finite state at step " + std::to_string(steps) + ", t = " + std::to_string(t) +
                             " s (output up to the previous frame is written)");
      if (run.bounded)
        for (Index i = 0; i < particles.n(); ++i) {
          const Vec<dim> x = particles.state().x(i);
          if (particles.kind(i) == ParticleKind::Boundary ||
              ((x.array() >= run.domain_lo.array()).all() && (x.array() <= run.domain_hi.array()).all()))
            continue;
          output(t);
          std::ostringstream where;
          where << x.transpose();
          throw NumericalError("SPH: particle " + std::to_string(particles.original_index(i)) +
                               " left the domain at step " + std::to_string(steps) + ", t = " + std::to_string(t) +
                               " s, at x = (" + where.str() + ") m (this state is written as the last frame)");
        }
      // Projections after the step (plastic return, wall contact): ARKODE must see the projected
      // state; the leapfrog reads it anyway.
      bool projected = plastic && system.return_to_yield() > 0;
      projected = system.enforce_walls(wall_impulse) > 0 || projected;
      if (projected && run.integrator.method != ExplicitMethod::Leapfrog) stepper->reset(t);
      if (t >= next_track) record_tracks(t);
      if (run.reorder_every > 0 && steps % run.reorder_every == 0) {
        system.reorder_by_cell();
        stepper->reset(t);
      }
      if (t >= t_stop * (1.0 - 1e-12) && t_stop == next_output) {
        output(t);
        next_output += run.output_interval;
        if (run.stop_at_h_limit && diagnostics.at_h_limit > 0)
          throw NumericalError("SPH: particle " +
                               std::to_string(particles.original_index(diagnostics.first_at_h_limit)) +
                               " reached the smoothing-length bound (HMIN or HMAX) by step " + std::to_string(steps) +
                               ", t = " + std::to_string(t) + " s; " + std::to_string(diagnostics.at_h_limit) +
                               " particles are at a bound");
        if (progress) {
          const double elapsed = step_clock.elapsed();
          std::cerr << "sph: step " << steps << ", t = " << t << " s of " << run.end_time
                    << " s, dt = " << stepper->stats().last_step << " s, ETA "
                    << elapsed / (t - t_begin) * (run.end_time - t) << " s\n";
        }
      }
      if (run.checkpoint_every > 0 && steps % run.checkpoint_every == 0) checkpoint(true);
      if (run.max_steps > 0 && steps >= run.max_steps) {
        stopped_early = true;
        break;
      }
    }
  } catch (const NumericalError& e) {
    // Keep what the run reached: a finite state becomes the checkpoint to continue from.
    if (!write || first_non_finite(particles) >= 0) throw;
    checkpoint(false);
    throw NumericalError(std::string(e.what()) + " (checkpoint written at t = " + std::to_string(t) +
                         " s: xefg run --restart " + out_dir.string() + " --set ...)");
  }
  if (!stopped_early) {
    if (t != last_output_time) output(t);
    if (run.checkpoint_every > 0) checkpoint(false);
  }
  if (!output_written) diagnostics = system.update_derived();  // a restart that wrote no frame
  const ExplicitStats stats = accumulated(earlier, stepper->stats());
  const SphTimings& timing = system.timings();
  const double n = particles.n();
  nlohmann::json summary;
  summary["particles"] = particles.n();
  summary["fluid_particles"] = particles.count(ParticleKind::Fluid);
  summary["boundary_particles"] = particles.count(ParticleKind::Boundary);
  summary["steps"] = steps;
  summary["threads"] = system.threads();
  summary["end_time_s"] = t;
  summary["rhs_evaluations"] = stats.rhs_evaluations;
  summary["steps_stability_limited"] = stats.stability_limited;
  summary["steps_accuracy_limited"] = stats.accuracy_limited;
  summary["error_test_failures"] = stats.error_test_failures;
  summary["last_step_s"] = stats.last_step;
  // Rates of this run's own work (a restart's: the continuation's), null when it did none.
  summary["particle_steps_per_s"] =
      rate(n * static_cast<double>(steps - (restart ? saved.steps : 0)), integrate_seconds);
  summary["particle_evaluations_per_s"] = rate(n * static_cast<double>(timing.evaluations), integrate_seconds);
  summary["pair_interactions_per_s"] = rate(timing.pair_interactions, timing.pair_loop);
  summary["pairs_per_particle"] = timing.pair_interactions / (n * std::max<long>(1, timing.evaluations));
  summary["bytes_per_particle"] = system.bytes_per_particle();
  summary["energy_drift_rel"] = max_drift / std::max(max_kinetic, std::numeric_limits<double>::min());
  summary["fragments"] = system.count_fragments(run.fragment_link);
  if (!options.walls.empty())
    summary["wall_impulse_Ns"] = std::vector<double>(wall_impulse.data(), wall_impulse.data() + dim);
  // No pairs (a single particle, distant blocks): no closest pair, null.
  summary["diagnostics"] = {
      {"min_pair_distance_m", finite_or_null(diagnostics.min_pair_distance)},
      {"min_pair_distance_over_d0", finite_or_null(diagnostics.min_pair_distance / options.spacing)},
      {"clumped_pairs", diagnostics.clumped_pairs},
      {"clumping_onset_s", clump_onset},
      {"mean_neighbours_initial", first_diagnostics.mean_neighbours},
      {"mean_neighbours", diagnostics.mean_neighbours},
      {"min_neighbours", diagnostics.min_neighbours},
      {"particles_at_h_limit", diagnostics.at_h_limit}};
  if (run.front.enabled) summary["front_final_m"] = last_front;
  summary["timings"] = {
      {"neighbour_search_s", timing.neighbour_search},
      {"particle_pass_s", timing.particle_pass},
      {"pair_loop_s", timing.pair_loop},
      {"integrator_other_s", integrate_seconds - timing.neighbour_search - timing.particle_pass - timing.pair_loop},
      {"output_s", io_seconds},
      {"total_s", total_clock.elapsed()},
      {"peak_rss_mb", peak_rss_mb()}};
  return summary;
}

template nlohmann::json run_sph<2>(ParticleSet<2>&, const SphOptions&, const SphRunOptions<2>&,
                                   const std::vector<SphProbe<2>>&, const std::filesystem::path&, bool, bool);
template nlohmann::json run_sph<3>(ParticleSet<3>&, const SphOptions&, const SphRunOptions<3>&,
                                   const std::vector<SphProbe<3>>&, const std::filesystem::path&, bool, bool);

}  // namespace xefg
