// Google Benchmark of the Q4 plane-stress linear-elasticity pipeline on a structured unit
// square with n × n cells, 2 (n + 1)² dofs: n = 70, 223, 706 give ≈ 1e4, 1e5, 1e6 dofs.
//
//   BM_Q4Pattern/<dofs>   Assembler<2>::build_pattern over the domain scheme
//   BM_Q4Assembly/<dofs>  Assembler<2>::add of LinearElasticity<2> into the pattern's matrix
//                         (values re-zeroed between iterations, outside the timing)
//   BM_Q4Cholmod/<dofs>   make_linear_solver("cholmod")->solve on the system with the xmin edge
//                         clamped (direct elimination) and a unit body force; factor_s and
//                         solve_s come from the SolveReport (factor_s includes the ordering)
//
// <dofs> is the nominal size (10000, 100000, 1000000); the counter `dofs` is the exact one.
// Benchmarks are registered size-major (all three of 1e4, then of 1e5, then of 1e6) and only
// one problem size is kept in memory at a time, so peak_rss_MB (getrusage, monotonic over the
// process) is the peak reached up to and including that size.
//
// XEFG_BENCH_THREADS=<n> sets the assembly thread count (default 2).
//
// Filter examples: --benchmark_filter='/10000$' (smallest size only, used by the CTest smoke
// test), --benchmark_filter=BM_Q4Assembly, --benchmark_filter=BM_Q4Cholmod/1000000.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/assembler.hpp"
#include "framework/assembly/essential_bc.hpp"
#include "framework/assembly/linear_elasticity.hpp"
#include "framework/assembly/loads.hpp"
#include "framework/core/timer.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "framework/solvers/linear_solver.hpp"

namespace {

using namespace xefg;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

/// Cells per direction for a nominal dof count: 2 (n + 1)² ≈ dofs.
int cells_for(long nominal_dofs) {
  return std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(nominal_dofs) / 2.0))) - 1);
}

constexpr ElasticModel kModel = ElasticModel::PlaneStress;
/// Assembly threads: XEFG_BENCH_THREADS, default 2 (the Assembler's and SolverOptions' default).
int assembly_threads() {
  static const int n = [] {
    const char* env = std::getenv("XEFG_BENCH_THREADS");
    return env && std::atoi(env) > 0 ? std::atoi(env) : 2;
  }();
  return n;
}

IsotropicElastic material() {
  IsotropicElastic m;
  m.youngs_modulus = 1.0;
  m.poisson_ratio = 0.3;
  return m;
}

/// One problem size: mesh, approximation, dofs, quadrature, pattern, assembled and
/// constrained system. Members reference each other, so it lives behind a unique_ptr.
struct Problem {
  explicit Problem(int n_cells)
      : n(n_cells),
        mesh(make_mesh(n_cells)),
        fe(mesh),
        dofs(fe.n_basis(), 2),
        domain(MeshGauss<2>::with_points_per_direction(mesh, 2)),
        assembler(fe, dofs, assembly_threads()) {
    auto t0 = clock_type::now();
    assembler.build_pattern({&domain});
    pattern_s = seconds_since(t0);
    raw.K = assembler.make_matrix();
    raw.f = Vector::Zero(dofs.n_field_dofs());
    raw.n_field_dofs = dofs.n_field_dofs();
    t0 = clock_type::now();
    assembler.add(domain, LinearElasticity<2>(kModel, material()), &raw.K, nullptr);
    assembly_s = seconds_since(t0);
    assembler.add(domain, VectorSource<2>::body_force(kModel, [](const Vec<2>&) { return Vec<2>(0.0, -1.0); }), nullptr,
                  &raw.f);
    constrained = raw;
    const std::vector<DirichletCondition<2>> bcs{DirichletCondition<2>{"xmin"}};
    const MaterialMap materials(material());
    const BcContext<2> context{kModel, materials, mesh, domain, assembler};
    make_bc_method<2>(BcOptions{})->impose(bcs, context, constrained);
  }

  static Mesh<2> make_mesh(int n_cells) {
    BoxSpec<2> spec;
    spec.divisions = {n_cells, n_cells};
    spec.cell_type = CellType::Q4;
    return structured_mesh(spec);
  }

  [[nodiscard]] double n_dofs() const { return static_cast<double>(dofs.n_field_dofs()); }

  int n;
  Mesh<2> mesh;
  LagrangeFE<2> fe;
  DofMap dofs;
  MeshGauss<2> domain;
  Assembler<2> assembler;
  LinearSystem raw;          ///< assembled K (pattern of the assembler) and body-force f
  LinearSystem constrained;  ///< raw with the xmin edge clamped
  double pattern_s = 0.0;    ///< latest measured build_pattern time
  double assembly_s = 0.0;   ///< latest measured mean stiffness-assembly time
};

/// The problem of one size; building another size releases the previous one first.
Problem& problem_for(long nominal_dofs) {
  static std::unique_ptr<Problem> current;
  const int n = cells_for(nominal_dofs);
  if (!current || current->n != n) {
    current.reset();
    current = std::make_unique<Problem>(n);
  }
  return *current;
}

void common_counters(benchmark::State& state, const Problem& p) {
  state.counters["dofs"] = p.n_dofs();
  state.counters["nnz"] = static_cast<double>(p.raw.K.nonZeros());
  state.counters["peak_rss_MB"] = peak_rss_mb();
  state.SetLabel(std::to_string(p.n) + "x" + std::to_string(p.n) + " Q4, " + std::to_string(assembly_threads()) +
                 " threads");
}

void BM_Q4Pattern(benchmark::State& state) {
  Problem& p = problem_for(state.range(0));
  double total = 0.0, make_matrix_total = 0.0;
  for (auto _ : state) {
    Assembler<2> assembler(p.fe, p.dofs, assembly_threads());
    auto t0 = clock_type::now();
    assembler.build_pattern({&p.domain});
    total += seconds_since(t0);
    state.PauseTiming();
    t0 = clock_type::now();
    SparseMatrix K = assembler.make_matrix();
    make_matrix_total += seconds_since(t0);
    benchmark::DoNotOptimize(K.valuePtr());
    state.ResumeTiming();
  }
  const double iters = static_cast<double>(state.iterations());
  p.pattern_s = total / iters;
  common_counters(state, p);
  state.counters["pattern_ms"] = 1e3 * p.pattern_s;
  state.counters["make_matrix_ms"] = 1e3 * make_matrix_total / iters;
  state.counters["graph_edges"] = static_cast<double>(p.assembler.n_graph_edges());
}

void BM_Q4Assembly(benchmark::State& state) {
  Problem& p = problem_for(state.range(0));
  const LinearElasticity<2> elasticity(kModel, material());
  SparseMatrix K = p.assembler.make_matrix();
  double total = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
    state.ResumeTiming();
    const auto t0 = clock_type::now();
    p.assembler.add(p.domain, elasticity, &K, nullptr);
    total += seconds_since(t0);
    benchmark::ClobberMemory();
  }
  p.assembly_s = total / static_cast<double>(state.iterations());
  common_counters(state, p);
  state.counters["assembly_ms"] = 1e3 * p.assembly_s;
  state.counters["ns_per_dof"] = 1e9 * p.assembly_s / p.n_dofs();
  state.counters["ns_per_cell"] = 1e9 * p.assembly_s / static_cast<double>(p.mesh.n_cells());
}

void BM_Q4Cholmod(benchmark::State& state) {
  Problem& p = problem_for(state.range(0));
  auto solver = make_linear_solver("cholmod", {});
  double factor = 0.0, solve = 0.0, rcond = -1.0;
  Vector u;
  for (auto _ : state) {
    SolveReport report;
    u = solver->solve(p.constrained.K, p.constrained.f, report);
    factor += report.factor_seconds;
    solve += report.solve_seconds;
    rcond = report.rcond_estimate;
    benchmark::DoNotOptimize(u.data());
  }
  const double iters = static_cast<double>(state.iterations());
  const double fn = p.constrained.f.norm();
  const double residual = (p.constrained.K * u - p.constrained.f).norm() / (fn > 0.0 ? fn : 1.0);
  if (!(residual < 1e-8)) state.SkipWithError(("CHOLMOD relative residual " + std::to_string(residual)).c_str());
  common_counters(state, p);
  state.counters["factor_s"] = factor / iters;
  state.counters["solve_s"] = solve / iters;
  state.counters["assembly_ms"] = 1e3 * p.assembly_s;
  state.counters["asm_over_factor"] = p.assembly_s / (factor / iters);
  state.counters["rel_residual"] = residual;
  state.counters["rcond"] = rcond;
}

struct Size {
  long nominal_dofs;
  int pattern_iterations;  ///< 0: let the library choose (honours --benchmark_min_time)
  int assembly_iterations;
  int cholmod_iterations;
};

void register_all() {
  // The 1e6 CHOLMOD factorisation takes seconds (reference BLAS): few fixed iterations for
  // the large sizes; the smallest size stays automatic so --benchmark_min_time governs it.
  const Size sizes[] = {{10000, 0, 0, 0}, {100000, 0, 10, 3}, {1000000, 5, 5, 1}};
  for (const Size& s : sizes) {
    auto* pattern = benchmark::RegisterBenchmark("BM_Q4Pattern", BM_Q4Pattern);
    auto* assembly = benchmark::RegisterBenchmark("BM_Q4Assembly", BM_Q4Assembly);
    auto* cholmod = benchmark::RegisterBenchmark("BM_Q4Cholmod", BM_Q4Cholmod);
    for (auto* b : {pattern, assembly, cholmod}) b->Arg(s.nominal_dofs)->Unit(benchmark::kMillisecond);
    if (s.pattern_iterations > 0) pattern->Iterations(s.pattern_iterations);
    if (s.assembly_iterations > 0) assembly->Iterations(s.assembly_iterations);
    if (s.cholmod_iterations > 0) cholmod->Iterations(s.cholmod_iterations);
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
