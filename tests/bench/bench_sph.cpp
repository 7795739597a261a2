// Google Benchmark of one SPH right-hand side evaluation (SphSystem<2>::rhs): the per-particle
// pass and the pair loop of a fluid block (Wendland C2, h = √2 d₀, fluid form, δ-SPH, Tait),
// and of a total-Lagrangian solid block (cubic spline, h = 1.3 d₀, hourglass control), on a
// jittered d₀ lattice at rest; the neighbour list is built before the timed loop (the Verlet
// skin holds it), and BM_SphSearch times its O(N) rebuild alone.
//
//   BM_SphFluidRhs/side:n/threads:t     n × n fluid particles, t threads
//   BM_SphFluidRhsLattice/side:n/threads:t the same block unperturbed and at rest
//   BM_SphTotalLagrangianRhs/side:n/threads:t
//   BM_SphSearch/side:n/threads:t       NeighbourList rebuild (cell list + CSR gather)
//
// Counters: particles, pairs_per_s (ordered pairs visited per second), particle_evals_per_s,
// s_per_pair (SI prefix: 20n = 20 ns), bytes_per_particle (SphSystem's model). The figures in summary.json
// (particle_steps_per_s of whole runs) are the end-to-end ones; these isolate the loops.
//
//   ./bin/xefg_bench_sph --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "meshfree/sph/sph_system.hpp"

namespace xefg {
namespace {

constexpr double d0 = 0.01;

/// side² particles on the d₀ lattice moved by up to jitter · d₀, with velocities up to
/// 100 · jitter · d₀ m/s per component (jitter 0: the lattice at rest).
ParticleSet<2> jittered_block(int side, ParticleKind kind, double cslh, double jitter = 0.1) {
  ParticleSet<2> p;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-jitter * d0, jitter * d0);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      p.add(Vec<2>(i * d0 + u(rng), j * d0 + u(rng)), Vec<2>(u(rng), u(rng)) * 10.0, 1000.0, 1000.0 * d0 * d0,
            cslh * d0, kind);
  p.finalise(kind == ParticleKind::Solid ? n_stress_components<2> : 0);
  return p;
}

void run_rhs(benchmark::State& state, ParticleSet<2>& p, const SphOptions& o) {
  SphSystem<2> system(p, o, static_cast<int>(state.range(1)));
  system.reorder_by_cell();
  std::vector<double> ydot(p.state_array().size());
  system.rhs(0.0, p.state_array().data(), ydot.data());  // builds the list
  const double pairs_before = system.timings().pair_interactions;
  long evaluations = 0;
  for (auto _ : state) {
    system.rhs(0.0, p.state_array().data(), ydot.data());
    benchmark::DoNotOptimize(ydot.data());
    ++evaluations;
  }
  const double pairs = system.timings().pair_interactions - pairs_before;
  state.counters["particles"] = static_cast<double>(p.n());
  state.counters["pairs_per_s"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate);
  state.counters["particle_evals_per_s"] =
      benchmark::Counter(static_cast<double>(p.n()) * static_cast<double>(evaluations), benchmark::Counter::kIsRate);
  state.counters["s_per_pair"] = benchmark::Counter(pairs, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_particle"] = system.bytes_per_particle();
}

SphOptions fluid_options() {
  SphOptions o;
  o.form = MomentumForm::Fluid;
  o.spacing = d0;
  o.cslh = 1.4142135623731;
  o.delta = 0.1;
  o.materials[0].eos = std::make_shared<const TaitEos>(1000.0, 20.0, 7.0);
  return o;
}

void BM_SphFluidRhs(benchmark::State& state) {
  ParticleSet<2> p = jittered_block(static_cast<int>(state.range(0)), ParticleKind::Fluid, 1.4142135623731);
  run_rhs(state, p, fluid_options());
}

// The same on the unperturbed lattice at rest (a run's first steps): every particle sees the
// same neighbour pattern, so the pair loop's branches predict perfectly.
void BM_SphFluidRhsLattice(benchmark::State& state) {
  ParticleSet<2> p = jittered_block(static_cast<int>(state.range(0)), ParticleKind::Fluid, 1.4142135623731, 0.0);
  run_rhs(state, p, fluid_options());
}

void BM_SphTotalLagrangianRhs(benchmark::State& state) {
  ParticleSet<2> p = jittered_block(static_cast<int>(state.range(0)), ParticleKind::Solid, 1.3);
  SphOptions o;
  o.kernel = KernelType::CubicSpline;
  o.spacing = d0;
  o.cslh = 1.3;
  o.solid_formulation = SolidFormulation::TotalLagrangian;
  o.hourglass = 0.1;
  o.materials[0].eos = std::make_shared<const LinearEos>(1000.0, 57.0);
  o.materials[0].strength.shear_modulus = 7e5;
  run_rhs(state, p, o);
}

void BM_SphSearch(benchmark::State& state) {
  ParticleSet<2> p = jittered_block(static_cast<int>(state.range(0)), ParticleKind::Fluid, 1.4142135623731);
  ThreadPool pool(static_cast<int>(state.range(1)));
  NeighbourList<2> list;
  const auto n = static_cast<std::size_t>(p.n());
  const std::vector<double> h(n, 1.4142135623731 * d0);
  for (auto _ : state) {
    list.build(p.state().positions(), h, support_per_h(KernelType::WendlandC2), pool, 0.1);
    benchmark::DoNotOptimize(list.n_pairs());
  }
  state.counters["particles"] = static_cast<double>(n);
  state.counters["particles_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->ArgNames({"side", "threads"})->Unit(benchmark::kMillisecond);
  for (const int side : {100, 316, 1000})
    for (const int threads : {1, 2}) b->Args({side, threads});
}

BENCHMARK(BM_SphFluidRhs)->Apply(sizes);
BENCHMARK(BM_SphFluidRhsLattice)->Apply(sizes);
BENCHMARK(BM_SphTotalLagrangianRhs)->Apply(sizes);
BENCHMARK(BM_SphSearch)->Apply(sizes);

}  // namespace
}  // namespace xefg

BENCHMARK_MAIN();
