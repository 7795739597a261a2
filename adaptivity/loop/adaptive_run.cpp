#include "adaptivity/loop/adaptive_run.hpp"

#include <cmath>
#include <memory>

#include "adaptivity/estimate/recovery_estimator.hpp"
#include "adaptivity/refine/longest_edge_bisection.hpp"
#include "framework/core/error.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/csv_writer.hpp"

namespace xefg {

AdaptiveResult run_adaptive(Mesh<2> mesh, const std::function<ElasticRunSpec<2>(const Mesh<2>&)>& spec_of,
                            const AdaptivityOptions& options, ElasticModel model,
                            const std::filesystem::path& out_dir) {
  if (options.strategy != "uniform" && options.strategy != "h")
    throw InputError("adaptivity: strategy '" + options.strategy + "' is not one of uniform, h");
  if (!(options.theta > 0.0 && options.theta <= 1.0))
    throw InputError("adaptivity: theta = " + std::to_string(options.theta) + " is not in (0, 1]");
  if (options.max_cycles < 1) throw InputError("adaptivity: max_cycles must be at least 1");
  AdaptiveResult result;
  CsvTable table({"cycle", "nodes", "cells", "dofs", "estimate", "true_error", "effectivity", "quadrature_error",
                  "solve_s", "estimate_s", "refine_s"});
  auto meshes = std::make_unique<Mesh<2>>(std::move(mesh));
  std::unique_ptr<Mesh<2>> previous;  // outlives the run that refers to it
  for (int cycle = 0;; ++cycle) {
    AdaptiveCycle row;
    row.cycle = cycle;
    Stopwatch clock;
    const ElasticRun<2> run(*meshes, spec_of(*meshes));
    row.solve_s = clock.lap();
    const ErrorEstimate estimate =
        recovery_estimate(*meshes, run.field(), run.error_scheme(), model, run.spec().problem.material);
    row.estimate_s = clock.lap();
    row.nodes = meshes->n_nodes(), row.cells = meshes->n_cells();
    result.last = run.summary();
    row.dofs = result.last["dofs"].get<Index>();
    row.estimate = estimate.relative();
    if (run.spec().exact) row.quadrature_error = run.errors().energy_rel;
    if (options.exact_energy) {
      const double u = *options.exact_energy;
      row.true_error = std::sqrt(std::max(u - run.errors().strain_energy, 0.0) / u);
    } else if (run.spec().exact) {
      row.true_error = run.errors().energy_rel;
    }
    if (row.true_error > 0.0) row.effectivity = row.estimate / row.true_error;
    const auto finish = [&](const std::string& why) {
      result.stop = why;
      result.cycles.push_back(row);
      table.add_row_values({static_cast<double>(row.cycle), static_cast<double>(row.nodes),
                            static_cast<double>(row.cells), static_cast<double>(row.dofs), row.estimate, row.true_error,
                            row.effectivity, row.quadrature_error, row.solve_s, row.estimate_s, row.refine_s});
    };
    if (options.target > 0.0 && row.estimate <= options.target) {
      finish("target");
      break;
    }
    if (cycle + 1 >= options.max_cycles) {
      finish("cycles");
      break;
    }
    std::vector<char> marked = options.strategy == "uniform"
                                   ? std::vector<char>(static_cast<std::size_t>(meshes->n_cells()), 1)
                                   : mark_cells(estimate.cell_eta2, options.marking, options.theta);
    auto refined = std::make_unique<Mesh<2>>(refine_longest_edge(*meshes, marked));
    row.refine_s = clock.lap();
    if (refined->n_nodes() > options.max_nodes) {
      finish("budget");
      break;
    }
    finish("");
    previous = std::move(meshes);
    meshes = std::move(refined);
  }
  if (!out_dir.empty()) table.write(out_dir / "cycles.csv");
  result.last["adaptivity"] = {{"strategy", options.strategy},
                               {"marking", to_string(options.marking)},
                               {"theta", options.theta},
                               {"cycles", result.cycles.size()},
                               {"stop", result.stop},
                               {"estimate", result.cycles.back().estimate},
                               {"true_error", result.cycles.back().true_error},
                               {"effectivity", result.cycles.back().effectivity}};
  return result;
}

}  // namespace xefg
