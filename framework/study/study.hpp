// Studies: a base scene run over variants (methods, options) × levels (resolutions,
// distortions), one output folder per run, a study.csv row per run (every numeric summary
// field, flattened: errors.*, timings.*, dofs, ...), observed convergence rates per variant,
// and the work-precision chart (work_precision.png: error against total time and dofs).
//
// Study file (TOML):
//   scene = "fem-q4.toml"            base scene, relative to the study file
//   title = "..."                     chart title
//   y = ["errors.energy_rel"]         error columns to chart and rate (default shown)
//   x_extra = "mesh.perturbation"     optional: also chart error against this level key
//   [levels]                          zipped lists: level i sets each key to its i-th value
//   "mesh.nx" = [8, 16, 32]
//   target = 0.01                     optional: report each variant's total time to reach
//                                     this value of the first y quantity (interpolated)
//   [[variant]]                       one line per variant in the chart
//   label = "Q4"
//   set = ["method.type=\"fem-q4\""]  --set style overrides
//   [variant.levels]                  optional: this variant's own levels (replaces [levels])
// Labels name run folders: letters, digits, '.', '_', '-' (not starting with '.'), unique, at
// most 64 characters; a study has at most 10000 runs. Errors name the study file, line and
// variant; the out folder is the study's own (RunFolder). A y key the first good run does not
// report is an InputError before the other runs.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "framework/plugin/registries.hpp"

namespace xefg {

struct StudyRates {
  std::string variant;
  std::string quantity;
  std::vector<double> rates;  ///< between successive levels, in terms of h (or dofs^(-1/dim))
};

struct StudyResult {
  std::filesystem::path csv, chart;
  bool chart_written = false;
  std::vector<StudyRates> rates;
  std::vector<std::pair<std::string, double>> time_to_target;  ///< NaN when not reached
  int n_runs = 0, n_failed = 0;
};

StudyResult run_study(const Registries& registries, const std::filesystem::path& study_file,
                      const std::filesystem::path& out_dir, const std::vector<std::string>& extra_overrides,
                      bool show_progress, bool force = false);

/// Observed rates −log(e_i / e_{i+1}) / log(h_{i+1} / h_i) between successive entries.
std::vector<double> observed_rates(const std::vector<double>& h, const std::vector<double>& error);

/// The cost at which the error first reaches `target`, log-log interpolated between the two
/// bracketing levels of (cost, error) pairs in level order (exact for e = C·t^(−q)); the first
/// cost if the first level already reaches it; NaN if no decreasing pair brackets it.
double time_to_target(const std::vector<std::pair<double, double>>& cost_error, double target);

/// The Python interpreter for charts: $PYTHON, else Debian's /usr/bin/python3, else python3.
std::string chart_python();

}  // namespace xefg
