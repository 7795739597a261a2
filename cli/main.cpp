// xefg: the command-line front end. Subcommands: run (one scene), study (a sweep), list
// (everything registered), describe NAME (parameters, defaults, units). Global --plugin LIB
// loads out-of-tree components before anything else (the only way code is loaded: a scene
// may name the plugins it needs, never load them). Exit codes: 0 ok, 1 run failed
// (summary.json holds the diagnostic), 2 bad input.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "apps/register_apps.hpp"
#include "framework/core/allocator_tuning.hpp"
#include "framework/core/error.hpp"
#include "framework/core/memory_guard.hpp"
#include "framework/core/parallel.hpp"
#include "framework/core/simd.hpp"
#include "framework/core/suggest.hpp"
#include "framework/io/scene.hpp"
#include "framework/plugin/plugin_loader.hpp"
#include "framework/study/run_scene.hpp"
#include "framework/study/study.hpp"

namespace {

/// "method" → "methods", "equation of state" → "equations of state", "family" → "families".
std::string plural(const std::string& kind) {
  const auto of = kind.find(" of ");
  if (of != std::string::npos) return plural(kind.substr(0, of)) + kind.substr(of);
  if (!kind.empty() && kind.back() == 'y') return kind.substr(0, kind.size() - 1) + "ies";
  return kind + "s";
}

template <class R>
void list_registry(const R& registry) {
  std::cout << plural(registry.kind()) << ":\n";
  for (const auto& name : registry.names())
    // At least two spaces between a long name and its description.
    std::cout << "  " << std::left << std::setw(18) << name << (name.size() >= 18 ? "  " : "")
              << registry.get(name).description << "\n";
}

template <class R>
bool describe_in(const R& registry, const std::string& name) {
  if (!registry.contains(name)) return false;
  const auto& e = registry.get(name);
  const std::string text = e.schema.describe(2);
  std::cout << registry.kind() << " '" << name << "': " << e.description << "\n" << text;
  if (e.distributed) std::cout << "  distributed: runs under mpirun -n P\n";
  if (!text.empty() && text.back() != '\n') std::cout << "\n";
  return true;
}

void print_summary(const nlohmann::json& s) {
  std::cout << "status " << s.value("status", "?");
  if (s.contains("method")) std::cout << "  method " << s["method"].get<std::string>();
  if (s.contains("dofs")) std::cout << "  dofs " << s["dofs"];
  if (s.contains("errors"))
    for (const auto& [k, v] : s["errors"].items()) std::cout << "  " << k << " " << v;
  if (s.contains("timings") && s["timings"].contains("total_s")) std::cout << "  total_s " << s["timings"]["total_s"];
  std::cout << "\n";
  if (s.contains("error")) std::cerr << "error: " << xefg::printable(s["error"].get<std::string>()) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  xefg::keep_freed_blocks();  // Newton loops reuse their large blocks (allocator_tuning.hpp)
  CLI::App cli{"xefg: partition-of-unity methods (FEM, EFG, SPH, X-FEM) on one core"};
  cli.require_subcommand(1);
  std::vector<std::string> plugins;
  cli.add_option("--plugin", plugins, "load an out-of-tree plugin (shared library) first")->type_name("LIB.so");

  auto* run = cli.add_subcommand("run", "run one scene: DIR/summary.json, VTK files");
  std::string scene_file, out_dir = "out";
  std::vector<std::string> overrides;
  run->add_option("scene", scene_file, "scene file (TOML)");
  std::string restart_dir;
  run->add_option("--restart", restart_dir,
                  "continue the run in DIR from its last checkpoint (its scene and overrides, then --set)")
      ->type_name("DIR");
  run->add_option("--out", out_dir, "output directory (created)");
  run->add_option("--set", overrides, "override a scene value, e.g. --set mesh.nx=32")->type_name("KEY=VALUE");
  bool force = false;
  run->add_flag("--force", force, "clear --out even when it holds files that are not an xefg run's");

  auto* study = cli.add_subcommand("study", "run a study: study.csv, rates.json, work_precision.png");
  std::string study_file, study_out = "out/study";
  std::vector<std::string> study_overrides;
  study->add_option("study", study_file, "study file (TOML)")->required();
  study->add_option("--out", study_out, "output directory (created)");
  study->add_option("--set", study_overrides, "override a value of the base scene")->type_name("KEY=VALUE");
  study->add_flag("--force", force, "clear --out even when it holds files that are not an xefg study's");

  auto* list = cli.add_subcommand("list", "list registered apps, methods, solvers and BC methods");
  auto* describe = cli.add_subcommand("describe", "describe a registered component's parameters");
  std::string describe_name;
  describe->add_option("name", describe_name, "component name")->required();

  // Bad command lines are bad input: exit 2 like every other input error (CLI11's own codes
  // are 100+); --help exits 0.
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  // A distributed launch (mpirun -n P): rank 0 speaks for all; only `run` of a distributed app
  // (its registry entry's property, checked by run_scene) runs with P > 1.
  const xefg::parallel::Launch launch = xefg::parallel::launch_from_environment();
  if (launch.rank > 0) {
    std::cout.rdbuf(nullptr);
    std::cerr.rdbuf(nullptr);
  }
  if (launch.size > 1) {
    if (!xefg::parallel::available()) {
      std::cerr << "error: this xefg was built without PETSc (XEFG_PETSC=OFF) and cannot run distributed (mpirun -n "
                << launch.size << "): run it without mpirun, or with -n 1\n";
      return 2;
    }
    if (!*run) {
      std::cerr << "error: only `xefg run` is distributed (mpirun -n " << launch.size << "): run `xefg "
                << cli.get_subcommands().front()->get_name() << "` without mpirun\n";
      return 2;
    }
  }
  const bool tty = isatty(STDERR_FILENO) != 0 && launch.size == 1;
  try {
    if (launch.size > 1) xefg::parallel::start();
    xefg::simd::check_environment();
    xefg::check_memory_environment();
    xefg::Registries registries;
    xefg::apps::register_builtin(registries);
    for (const auto& p : plugins) xefg::load_plugin(p, registries);
    if (*list) {
      xefg::for_each_registry(registries, [](const auto& r) { list_registry(r); });
      return 0;
    }
    if (*describe) {
      bool found = false;
      std::vector<std::string> all;
      xefg::for_each_registry(registries, [&](const auto& r) {
        if (!found) found = describe_in(r, describe_name);
        for (const auto& n : r.names()) all.push_back(n);
      });
      if (found) return 0;
      std::cerr << "error: nothing registered as '" << xefg::shown(describe_name) << "'"
                << xefg::did_you_mean_suffix(describe_name, all) << " (see `xefg list`)\n";
      return 2;
    }
    if (*run) {
      if (!restart_dir.empty()) {
        // The restart's folder, scene and earlier overrides all come from DIR/run.json.
        if (!scene_file.empty())
          throw xefg::InputError("run --restart " + xefg::shown(restart_dir) + ": a scene file ('" +
                                 xefg::shown(scene_file) +
                                 "') cannot be given too; the run's own scene is read from its run.json");
        if (run->count("--out") > 0)
          throw xefg::InputError("run --restart " + xefg::shown(restart_dir) +
                                 ": --out cannot be given too; a restart continues in DIR itself");
        const auto record = xefg::read_run_record(restart_dir);
        scene_file = record.scene_file.string();
        overrides.insert(overrides.begin(), record.overrides.begin(), record.overrides.end());
        out_dir = restart_dir;
      } else if (scene_file.empty()) {
        throw xefg::InputError("run: a scene file is required (or --restart DIR)");
      }
      xefg::SceneSource scene = xefg::parse_scene_file(scene_file);
      for (const auto& o : overrides) xefg::apply_override(scene, o);
      const auto summary = xefg::run_scene(registries, scene, out_dir, tty, force, overrides, !restart_dir.empty());
      print_summary(summary);
      std::cout << "wrote " << (std::filesystem::path(out_dir) / "summary.json").string() << "\n";
      return summary.value("status", "") == "ok" ? 0 : 1;
    }
    if (*study) {
      const auto r = xefg::run_study(registries, study_file, study_out, study_overrides, tty, force);
      std::cout << "rates (successive refinements, in h):\n";
      for (const auto& rate : r.rates) {
        std::cout << "  " << std::left << std::setw(20) << rate.variant << " " << std::setw(20) << rate.quantity;
        for (const double v : rate.rates) std::cout << " " << std::fixed << std::setprecision(2) << v;
        std::cout << "\n";
      }
      for (const auto& [label, t] : r.time_to_target)
        std::cout << "  time to target  " << std::left << std::setw(20) << label << " "
                  << (std::isnan(t) ? std::string("not reached") : std::to_string(t) + " s") << "\n";
      std::cout << "wrote " << r.csv.string();
      if (r.chart_written) std::cout << ", " << r.chart.string();
      std::cout << " (" << r.n_runs << " runs, " << r.n_failed << " failed)\n";
      return r.n_failed == 0 ? 0 : 1;
    }
  } catch (const xefg::InputError& e) {
    std::cerr << "error: " << xefg::printable(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << xefg::printable(e.what()) << "\n";
    return 1;
  }
  return 0;
}
