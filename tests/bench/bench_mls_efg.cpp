// Google Benchmark of MLS (EFG) shape-function evaluation and of EFG stiffness assembly, the
// latter against Q4 FEM on the same structured grid.
//
//   BM_MlsEvaluate2D/cells:100/ppd:4           Mls<2>::evaluate (values + gradients), linear
//                                              basis, dilation 2, cubic spline, rectangular
//                                              supports, on the nodes of a 100 × 100 Q4 grid of
//                                              [0,1]², at the 4 × 4 Gauss points of every cell
//   BM_MlsEvaluate3D/cells:20/ppd:{2,3}        the same in 3D, 20³ H8 cells, 2³ or 3³ points/cell
//   BM_MlsEvaluate2DQuadratic/cells:100/ppd:4  quadratic basis, dilation 3 (reference)
//   BM_MlsEvaluateCells2D/cells:100/ppd:{4,2}  Mls<2>::evaluate_group on each cell's points (what
//   BM_MlsEvaluateCells3D/cells:20/ppd:2       assembly calls), checked against evaluate()
//   BM_EfgAssembly/cells:n/asm_threads:t/gauss:g   Assembler<2>::add of LinearElasticity<2>
//                                              (plane stress): MLS on the nodes of an n × n Q4
//                                              grid, g × g Gauss on its cells (g = 4, 3, 2) or
//                                              SCNI (g = 0), t assembly threads
//   BM_Q4AssemblySameNodes/cells:n/asm_threads:t   Q4 FEM, 2 × 2 Gauss, same grid
//
// MLS evaluation runs on one thread; points are precomputed (MeshGauss::cell_points) and
// evaluated with no cell hint (PointHint<dim>{}), so the timing includes the neighbour search.
// items_per_second = evaluation points per second. Counters: avg_neighbours (mean number of
// non-zero shape functions per point), min/max_neighbours, points, s_per_point (printed with SI prefix, e.g. 800n = 800
// ns), max_err (worst |Σφ − 1|, |Σφ x_I − x|, |Σ∇φ| over the points; > 1e-8 marks an error).
//
// Assembly: build_pattern and make_matrix are outside the timing; the matrix values are
// re-zeroed between iterations outside the timing (manual timing: the reported time is the
// add() call only). BM_EfgAssembly also times the Q4 assembly of the same grid with the same
// thread count, before its timed loop (one warm-up and kQ4Reps repetitions) and once after each
// EFG iteration (untimed), and reports
//   efg_ms, q4_ms, efg_over_q4 (ratio of means), efg_over_q4_min (ratio of the fastest runs),
//   efg_over_q4_paired (median over the iterations of EFG run / the Q4 run right after it: both
//   under the same load; the figure to quote on a shared machine), mls_eval_ms (one pass of
//   Mls<2>::evaluate_group over the cells, one thread, no assembly; Gauss only), mls_share
//   (mls_eval_ms / efg_ms for 1 thread; an estimate of the fraction of the assembly spent in MLS
//   evaluation), pattern_s, nnz, dofs, avg_cell_support (basis functions per integration cell),
//   simd_lanes (4: the AVX2 + FMA stiffness and MLS kernels ran; 2: SSE2, e.g. with
//   XEFG_SIMD=sse2; see framework/core/simd.hpp).
// Note: Assembler::add runs serially when the scheme has < 4000 cells, so n = 50 (2500 cells)
// runs on one thread whatever asm_threads says.
//
// Smoke filter (CTest): --benchmark_filter='BM_MlsEvaluate2D/|cells:50/asm_threads:1/(gauss:4/)?manual_time'
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "framework/approx/lagrange_fe.hpp"
#include "framework/assembly/assembler.hpp"
#include "framework/assembly/linear_elasticity.hpp"
#include "framework/core/simd.hpp"
#include "framework/core/timer.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/mesh/structured_mesh.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"
#include "meshfree/efg/mls.hpp"
#include "meshfree/efg/nodal_integration.hpp"

namespace {

using namespace xefg;
using clock_type = std::chrono::steady_clock;

double seconds_since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

constexpr ElasticModel kModel = ElasticModel::PlaneStress;
constexpr int kQ4Reps = 5;

IsotropicElastic material() {
  IsotropicElastic m;
  m.youngs_modulus = 1.0;
  m.poisson_ratio = 0.3;
  return m;
}

template <int dim>
Mesh<dim> box_mesh(int n_cells) {
  BoxSpec<dim> spec;
  for (int k = 0; k < dim; ++k) spec.divisions[static_cast<std::size_t>(k)] = n_cells;
  spec.cell_type = dim == 2 ? CellType::Q4 : CellType::H8;
  return structured_mesh(spec);
}

MlsOptions mls_options(int order, double dilation) {
  MlsOptions o;
  o.basis_order = order;
  o.dilation = dilation;
  o.kernel = KernelType::CubicSpline;
  o.rectangular = true;
  return o;
}

/// All points of a scheme, cell after cell.
template <int dim>
std::vector<Vec<dim>> scheme_points(const QuadratureScheme<dim>& scheme) {
  std::vector<Vec<dim>> xs;
  std::vector<QuadraturePoint<dim>> cell;
  for (Index c = 0; c < scheme.n_cells(); ++c) {
    scheme.cell_points(c, cell);
    for (const auto& p : cell) xs.push_back(p.x);
  }
  return xs;
}

// ---------------------------------------------------------------------------------------
// MLS evaluation

/// per_cell: Mls::evaluate_group on each cell's points (what assembly calls) instead of
/// evaluate() point by point.
template <int dim>
void mls_evaluate(benchmark::State& state, int order, double dilation, bool per_cell = false) {
  const int n_cells = static_cast<int>(state.range(0));
  const int ppd = static_cast<int>(state.range(1));
  const Mesh<dim> mesh = box_mesh<dim>(n_cells);
  const auto mls = Mls<dim>::on_mesh_nodes(mesh, mls_options(order, dilation));
  const auto scheme = MeshGauss<dim>::with_points_per_direction(mesh, ppd);
  const std::vector<Vec<dim>> xs = scheme_points(scheme);
  ShapeSet<dim> shapes;

  // Untimed pass: neighbour statistics and a partition-of-unity / linear-reproduction check.
  double total = 0.0, worst = 0.0;
  int min_n = 1 << 30, max_n = 0;
  for (const auto& x : xs) {
    mls->evaluate(x, PointHint<dim>{}, shapes);
    total += shapes.size();
    min_n = std::min(min_n, shapes.size());
    max_n = std::max(max_n, shapes.size());
    double sum = 0.0;
    Vec<dim> xr = Vec<dim>::Zero(), gsum = Vec<dim>::Zero();
    for (int i = 0; i < shapes.size(); ++i) {
      sum += shapes.values[static_cast<std::size_t>(i)];
      xr += shapes.values[static_cast<std::size_t>(i)] * mls->basis_node(shapes.ids[static_cast<std::size_t>(i)]);
      gsum += shapes.grads[static_cast<std::size_t>(i)];
    }
    worst = std::max({worst, std::abs(sum - 1.0), (xr - x).cwiseAbs().maxCoeff(), gsum.cwiseAbs().maxCoeff()});
  }
  if (!(worst < 1e-8)) state.SkipWithError(("MLS reproduction error " + std::to_string(worst)).c_str());

  std::size_t per_group = 1;
  for (int k = 0; k < dim; ++k) per_group *= static_cast<std::size_t>(ppd);
  const std::vector<PointHint<dim>> hints(per_group);
  ShapeTable<dim> table;
  if (per_cell) {  // the group evaluation must agree with the pointwise one
    for (std::size_t c = 0; c * per_group < xs.size(); c += 97) {
      const std::span<const Vec<dim>> group(xs.data() + c * per_group, per_group);
      mls->evaluate_group(group, hints, table);
      for (std::size_t q = 0; q < per_group; ++q) {
        mls->evaluate(group[q], PointHint<dim>{}, shapes);
        double sum = 0.0;
        for (std::size_t i = 0; i < table.ids.size(); ++i) sum += table.values[q * table.ids.size() + i];
        worst = std::max(worst, std::abs(sum - 1.0));
        for (int i = 0; i < shapes.size(); ++i) {
          const auto at = std::find(table.ids.begin(), table.ids.end(), shapes.ids[static_cast<std::size_t>(i)]);
          const std::size_t k = q * table.ids.size() + static_cast<std::size_t>(at - table.ids.begin());
          worst = std::max(worst, at == table.ids.end()
                                      ? 1.0
                                      : std::abs(table.values[k] - shapes.values[static_cast<std::size_t>(i)]) +
                                            (table.grads[k] - shapes.grads[static_cast<std::size_t>(i)]).norm());
        }
      }
    }
    if (!(worst < 1e-8)) state.SkipWithError(("MLS group evaluation differs by " + std::to_string(worst)).c_str());
  }
  for (auto _ : state) {
    if (per_cell) {
      for (std::size_t b = 0; b < xs.size(); b += per_group) {
        mls->evaluate_group(std::span<const Vec<dim>>(xs.data() + b, per_group), hints, table);
        benchmark::DoNotOptimize(table.values.data());
        benchmark::DoNotOptimize(table.grads.data());
      }
    } else {
      for (const auto& x : xs) {
        mls->evaluate(x, PointHint<dim>{}, shapes);
        benchmark::DoNotOptimize(shapes.values.data());
        benchmark::DoNotOptimize(shapes.grads.data());
      }
    }
    benchmark::ClobberMemory();
  }
  const auto n_points = static_cast<double>(xs.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(xs.size()));
  state.counters["points"] = n_points;
  state.counters["avg_neighbours"] = total / n_points;
  state.counters["min_neighbours"] = min_n;
  state.counters["max_neighbours"] = max_n;
  state.counters["s_per_point"] = benchmark::Counter(n_points * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["basis_size"] = mls->basis_size();
  state.counters["max_err"] = worst;
  state.SetLabel(std::string(dim == 2 ? "Q4 " : "H8 ") + std::to_string(n_cells) + "^" + std::to_string(dim) +
                 " nodes, " + (order == 1 ? "linear" : "quadratic") + ", dilation " +
                 std::to_string(dilation).substr(0, 3) + (per_cell ? ", per cell" : ", per point") + ", 1 thread");
}

void BM_MlsEvaluate2D(benchmark::State& state) {
  mls_evaluate<2>(state, 1, 2.0);
}
void BM_MlsEvaluateCells2D(benchmark::State& state) {
  mls_evaluate<2>(state, 1, 2.0, true);
}
void BM_MlsEvaluateCells3D(benchmark::State& state) {
  mls_evaluate<3>(state, 1, 2.0, true);
}
void BM_MlsEvaluate3D(benchmark::State& state) {
  mls_evaluate<3>(state, 1, 2.0);
}
void BM_MlsEvaluate2DQuadratic(benchmark::State& state) {
  mls_evaluate<2>(state, 2, 3.0);
}

// ---------------------------------------------------------------------------------------
// Assembly: EFG (MLS, 4 × 4 Gauss) vs Q4 FEM (2 × 2 Gauss) on the same n × n grid

/// gauss = g: g × g Gauss on the grid's cells; gauss = 0: SCNI (one cell per node).
std::unique_ptr<QuadratureScheme<2>> efg_scheme(const Mesh<2>& mesh, int gauss) {
  if (gauss == 0) return std::make_unique<NodalIntegration>(mesh.nodes, NodalIntegration::boundary_of(mesh), true);
  return std::make_unique<MeshGauss<2>>(MeshGauss<2>::with_points_per_direction(mesh, gauss));
}

struct EfgProblem {
  EfgProblem(int n_cells, int gauss)
      : n(n_cells),
        ppd(gauss),
        mesh(box_mesh<2>(n_cells)),
        mls(Mls<2>::on_mesh_nodes(mesh, mls_options(1, 2.0))),
        dofs(mls->n_basis(), 2),
        scheme(efg_scheme(mesh, gauss)),
        domain(*scheme) {}
  int n;
  int ppd;
  Mesh<2> mesh;
  std::unique_ptr<Mls<2>> mls;
  DofMap dofs;
  std::unique_ptr<QuadratureScheme<2>> scheme;
  const QuadratureScheme<2>& domain;
  double mls_eval_s = -1.0;  ///< one pass of Mls::evaluate_group over the cells (measured once)
};

struct Q4Problem {
  Q4Problem(int n_cells, int gauss)
      : n(n_cells),
        ppd(gauss),
        mesh(box_mesh<2>(n_cells)),
        fe(mesh),
        dofs(fe.n_basis(), 2),
        domain(MeshGauss<2>::with_points_per_direction(mesh, gauss)) {}
  int n;
  int ppd;
  Mesh<2> mesh;
  LagrangeFE<2> fe;
  DofMap dofs;
  MeshGauss<2> domain;
};

/// One problem per kind in memory; a new size or rule releases the previous one first.
template <class P>
P& problem_for(int n, int ppd) {
  static std::unique_ptr<P> current;
  if (!current || current->n != n || current->ppd != ppd) {
    current.reset();
    current = std::make_unique<P>(n, ppd);
  }
  return *current;
}

/// Assembler with its pattern and a zero matrix of that pattern.
struct Assembly {
  template <class Approx>
  Assembly(const Approx& approx, const DofMap& dofs, const QuadratureScheme<2>& domain, int threads)
      : assembler(approx, dofs, threads), scheme(domain) {
    const auto t0 = clock_type::now();
    assembler.build_pattern({&domain});
    pattern_s = seconds_since(t0);
    K = assembler.make_matrix();
  }
  /// One timed add() into a re-zeroed K.
  double run(const LinearElasticity<2>& elasticity) {
    std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
    const auto t0 = clock_type::now();
    assembler.add(scheme, elasticity, &K, nullptr);
    const double s = seconds_since(t0);
    benchmark::ClobberMemory();
    return s;
  }
  Assembler<2> assembler;
  const QuadratureScheme<2>& scheme;
  SparseMatrix K;
  double pattern_s = 0.0;
};

void assembly_counters(benchmark::State& state, const Assembly& a, const DofMap& dofs, int n, int threads,
                       const char* what) {
  state.counters["dofs"] = dofs.n_field_dofs();
  state.counters["nnz"] = static_cast<double>(a.K.nonZeros());
  state.counters["pattern_s"] = a.pattern_s;
  state.counters["peak_rss_MB"] = peak_rss_mb();
  state.counters["simd_lanes"] = simd::wide() ? 4 : 2;
  state.SetLabel(std::to_string(n) + "x" + std::to_string(n) + " " + what + ", " + std::to_string(threads) +
                 " asm thread(s)" + (n * n < 4000 && threads > 1 ? " (serial: < 4000 cells)" : ""));
}

void BM_EfgAssembly(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const int gauss = static_cast<int>(state.range(2));
  const LinearElasticity<2> elasticity(kModel, material());

  // Q4 reference on the same grid and thread count: before the timed loop (mean and fastest),
  // then once after each EFG run (paired ratio).
  double q4_s = 0.0, q4_min_s = 1e300;
  Q4Problem& q = problem_for<Q4Problem>(n, 2);
  Assembly qa(q.fe, q.dofs, q.domain, threads);
  qa.run(elasticity);  // warm-up
  for (int r = 0; r < kQ4Reps; ++r) {
    const double s = qa.run(elasticity);
    q4_s += s;
    q4_min_s = std::min(q4_min_s, s);
  }
  q4_s /= kQ4Reps;

  EfgProblem& p = problem_for<EfgProblem>(n, gauss);
  if (p.mls_eval_s < 0.0 && gauss > 0) {  // what assembly calls: one group per cell
    std::vector<QuadraturePoint<2>> points;
    std::vector<Vec<2>> x;
    std::vector<PointHint<2>> hints;
    ShapeTable<2> table;
    const auto t0 = clock_type::now();
    for (Index c = 0; c < p.domain.n_cells(); ++c) {
      p.domain.cell_points(c, points);
      x.resize(points.size());
      hints.resize(points.size());
      for (std::size_t q = 0; q < points.size(); ++q) x[q] = points[q].x, hints[q] = points[q].hint;
      p.mls->evaluate_group(x, hints, table);
      benchmark::DoNotOptimize(table.values.data());
    }
    p.mls_eval_s = seconds_since(t0);
  }
  Assembly a(*p.mls, p.dofs, p.domain, threads);
  double total = 0.0, efg_min_s = 1e300;
  std::vector<double> paired;  // EFG run / the Q4 run right after it (same load on the machine)
  for (auto _ : state) {
    const double s = a.run(elasticity);
    state.SetIterationTime(s);
    total += s;
    efg_min_s = std::min(efg_min_s, s);
    paired.push_back(s / qa.run(elasticity));
  }
  std::sort(paired.begin(), paired.end());
  const double efg_s = total / static_cast<double>(state.iterations());
  const std::string rule = gauss == 0 ? "SCNI" : std::to_string(gauss) + "x" + std::to_string(gauss) + " Gauss";
  assembly_counters(state, a, p.dofs, n, threads, ("EFG (MLS linear, dilation 2, " + rule + ")").c_str());
  state.counters["efg_ms"] = 1e3 * efg_s;
  state.counters["q4_ms"] = 1e3 * q4_s;
  state.counters["efg_over_q4"] = efg_s / q4_s;
  state.counters["efg_over_q4_min"] = efg_min_s / q4_min_s;
  state.counters["efg_over_q4_paired"] = paired.empty() ? 0.0 : paired[paired.size() / 2];
  if (gauss > 0) {
    state.counters["mls_eval_ms"] = 1e3 * p.mls_eval_s;
    state.counters["mls_share"] = p.mls_eval_s / efg_s;
  }
  std::vector<Index> ids;
  double support = 0.0;
  int sampled = 0;
  const Index stride = std::max<Index>(1, p.domain.n_cells() / 500);
  for (Index c = 0; c < p.domain.n_cells(); c += stride, ++sampled) {
    p.domain.cell_support(c, *p.mls, ids);
    support += static_cast<double>(ids.size());
  }
  state.counters["avg_cell_support"] = support / sampled;
}

void BM_Q4AssemblySameNodes(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  const LinearElasticity<2> elasticity(kModel, material());
  Q4Problem& q = problem_for<Q4Problem>(n, 2);
  Assembly a(q.fe, q.dofs, q.domain, threads);
  double total = 0.0;
  for (auto _ : state) {
    const double s = a.run(elasticity);
    state.SetIterationTime(s);
    total += s;
  }
  assembly_counters(state, a, q.dofs, n, threads, "Q4 (2x2 Gauss)");
  state.counters["q4_ms"] = 1e3 * total / static_cast<double>(state.iterations());
}

void register_all() {
  benchmark::RegisterBenchmark("BM_MlsEvaluate2D", BM_MlsEvaluate2D)
      ->ArgNames({"cells", "ppd"})
      ->Args({100, 4})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_MlsEvaluateCells2D", BM_MlsEvaluateCells2D)
      ->ArgNames({"cells", "ppd"})
      ->Args({100, 4})
      ->Args({100, 2})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_MlsEvaluateCells3D", BM_MlsEvaluateCells3D)
      ->ArgNames({"cells", "ppd"})
      ->Args({20, 2})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_MlsEvaluate3D", BM_MlsEvaluate3D)
      ->ArgNames({"cells", "ppd"})
      ->Args({20, 2})
      ->Args({20, 3})
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_MlsEvaluate2DQuadratic", BM_MlsEvaluate2DQuadratic)
      ->ArgNames({"cells", "ppd"})
      ->Args({100, 4})
      ->Unit(benchmark::kMillisecond);
  // Size-major so that one EFG and one Q4 problem are in memory at a time. The large size uses
  // fixed iteration counts (an EFG add at n = 200 takes up to half a second). gauss:4 is the
  // acceptance tests' rule; gauss:3 matches its accuracy to three digits on the cantilever,
  // gauss:2 costs about 1 % of the energy error there; gauss:0 is SCNI.
  for (const int n : {50, 200}) {
    for (const int g : {4, 3, 2, 0})
      for (const int t : {1, 2}) {
        if (n < 200 && t > 1) continue;  // < 4000 cells: serial anyway
        auto* b = benchmark::RegisterBenchmark("BM_EfgAssembly", BM_EfgAssembly)
                      ->ArgNames({"cells", "asm_threads", "gauss"})
                      ->Args({n, t, g})
                      ->UseManualTime()
                      ->Unit(benchmark::kMillisecond);
        if (n >= 200) b->Iterations(5);
      }
    for (const int t : {1, 2}) {
      auto* b = benchmark::RegisterBenchmark("BM_Q4AssemblySameNodes", BM_Q4AssemblySameNodes)
                    ->ArgNames({"cells", "asm_threads"})
                    ->Args({n, t})
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
      if (n >= 200) b->Iterations(20);
    }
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
