#include "framework/study/run_scene.hpp"

#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <iostream>

#include "framework/core/error.hpp"
#include "framework/core/simd.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/json_file.hpp"

namespace xefg {

const Registry<AppRunner>::Entry& scene_app(const Registries& registries, const SceneSource& scene) {
  const auto* node = scene.table.get("app");
  const std::string where = scene.file.string();
  if (!node)
    throw InputError(where + ": missing required key 'app' (the experiment to run; known: " + [&] {
      std::string s;
      for (const auto& n : registries.apps.names()) s += (s.empty() ? "" : ", ") + n;
      return s;
    }() + ")");
  const auto& src = node->source();
  const std::string at = where + ":" + std::to_string(src.begin.line) + ":" + std::to_string(src.begin.column) + ": ";
  const auto name = node->value<std::string>();
  if (!name) throw InputError(at + "key 'app' must be a string");
  try {
    return registries.apps.get(*name);
  } catch (const InputError& e) {
    throw InputError(at + e.what());
  }
}

namespace {

// The schema the scene is validated against: the app's own keys plus `app` itself.
Schema scene_schema(const Registry<AppRunner>::Entry& app) {
  Schema s(app.schema.description());
  s.add_string("app", app.name, "experiment app");
  s.add_string_list("plugins", {}, "plugin libraries the scene needs (loaded by `xefg run`, relative to the scene)");
  s.extend(app.schema);
  return s;
}

}  // namespace

namespace {

// An entry an earlier run wrote: stale temporaries always; outputs (VTK, JSON, CSV, charts, the
// study's runs/) only when the folder holds an xefg run (its summary.json or study.csv), so a
// user's own data.csv in --out is never taken for ours.
bool is_run_output(const std::filesystem::directory_entry& e, bool holds_a_run) {
  const std::string name = e.path().filename().string();
  const std::string ext = e.path().extension().string();
  if (name.find(".tmp.") != std::string::npos) return true;
  if (!holds_a_run) return false;
  if (e.is_directory()) return name == "runs";
  return ext == ".vtu" || ext == ".vtp" || ext == ".pvd" || ext == ".json" || ext == ".csv" || ext == ".png" ||
         ext == ".bin";
}

void collect_non_finite(const nlohmann::json& j, const std::string& prefix, std::vector<std::string>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      collect_non_finite(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect_non_finite(j[i], prefix + "[" + std::to_string(i) + "]", out);
  } else if (j.is_number_float() && !std::isfinite(j.get<double>())) {
    out.push_back(prefix);
  }
}

// What a signal handler may write: the failed summary of the run in progress, prepared before
// the run starts (open, write, rename and _exit are async-signal-safe).
struct InterruptRecord {
  std::string summary_text;
  std::string tmp_path, final_path;
};
InterruptRecord* volatile interrupt_record = nullptr;

extern "C" void on_interrupt(int signal) {
  if (const InterruptRecord* r = interrupt_record) {
    const int fd = ::open(r->tmp_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      const ssize_t n = ::write(fd, r->summary_text.data(), r->summary_text.size());
      ::close(fd);
      if (n == static_cast<ssize_t>(r->summary_text.size())) ::rename(r->tmp_path.c_str(), r->final_path.c_str());
    }
  }
  ::_exit(128 + signal);
}

// Installs the handlers for the scope of one run (the previous ones come back after it).
class InterruptGuard {
 public:
  explicit InterruptGuard(InterruptRecord& record) {
    interrupt_record = &record;
    struct sigaction action {};
    action.sa_handler = on_interrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  ~InterruptGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
    interrupt_record = nullptr;
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace

void prepare_run_folder(const std::filesystem::path& out_dir, bool force) {
  std::error_code ec;
  const std::string named = "output directory '" + out_dir.string() + "'";
  if (std::filesystem::exists(out_dir, ec) && !std::filesystem::is_directory(out_dir, ec))
    throw InputError(named + " is a file, not a directory; choose another --out");
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError(named + " cannot be created: " + ec.message() + "; choose another --out");
  std::vector<std::filesystem::path> ours, foreign;
  // run.json is written before the app runs, so a run that stopped with a bad-input error is
  // recognised too.
  const bool holds_a_run = std::filesystem::exists(out_dir / "summary.json", ec) ||
                           std::filesystem::exists(out_dir / "study.csv", ec) ||
                           std::filesystem::exists(out_dir / "run.json", ec);
  for (const auto& e : std::filesystem::directory_iterator(out_dir, ec))
    (is_run_output(e, holds_a_run) ? ours : foreign).push_back(e.path());
  if (ec) throw InputError(named + " cannot be read: " + ec.message());
  if (!foreign.empty() && !force)
    throw InputError(named + " holds files that are not an xefg run's (e.g. '" + foreign.front().filename().string() +
                     "'); a run owns its folder: choose another --out, or pass --force to clear it");
  if (force) ours.insert(ours.end(), foreign.begin(), foreign.end());
  if (ours.empty()) return;
  for (const auto& p : ours) std::filesystem::remove_all(p, ec);
  std::cerr << "xefg: cleared the earlier run in " << out_dir.string() << " (" << ours.size() << " entries)\n";
}

std::vector<std::string> non_finite_keys(const nlohmann::json& summary) {
  std::vector<std::string> out;
  collect_non_finite(summary, "", out);
  return out;
}

nlohmann::json run_scene(const Registries& registries, const SceneSource& scene, const std::filesystem::path& out_dir,
                         bool show_progress, bool force, const std::vector<std::string>& overrides, bool restart) {
  const auto& app = scene_app(registries, scene);
  const Parameters params = validate(scene_schema(app), scene);
  if (restart) {
    if (!std::filesystem::is_directory(out_dir))
      throw InputError("--restart " + out_dir.string() + ": no such run folder");
  } else {
    prepare_run_folder(out_dir, force);
  }
  write_json(out_dir / "run.json",
             nlohmann::json{{"scene", std::filesystem::absolute(scene.file).string()}, {"overrides", overrides}});
  RunContext context{out_dir, scene.file, show_progress, restart};
  nlohmann::json summary;
  Stopwatch clock;
  InterruptRecord record;
  record.summary_text = nlohmann::json{{"status", "failed"},
                                       {"error", "interrupted (SIGINT or SIGTERM) during the run"},
                                       {"app", app.name},
                                       {"scene", scene.file.string()},
                                       {"inputs", params.to_json()}}
                            .dump(2) +
                        "\n";
  record.final_path = (out_dir / "summary.json").string();
  record.tmp_path = (out_dir / ".summary.json.interrupted").string();
  const InterruptGuard guard(record);
  try {
    summary = app.factory(params, context);
    // An app may report its own failure with partial results (a load-stepping run that stopped).
    if (!summary.contains("status")) summary["status"] = "ok";
    if (const auto bad = non_finite_keys(summary); !bad.empty() && summary["status"] == "ok") {
      std::string keys;
      for (const auto& k : bad) keys += (keys.empty() ? "" : ", ") + k;
      summary["status"] = "failed";
      summary["error"] = "non-finite results (" + keys +
                         "): the solve broke down or the scales are extreme (check E, loads and sizes; "
                         "values near 1e-300 or 1e300 overflow in energies and norms)";
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = e.what();
    summary["timings"] = {{"total_s", clock.elapsed()}};
  }
  summary["app"] = app.name;
  summary["simd"] = simd::width_name();
  summary["scene"] = scene.file.string();
  summary["inputs"] = params.to_json();
  write_json(out_dir / "summary.json", summary);
  return summary;
}

RunRecord read_run_record(const std::filesystem::path& out_dir) {
  const auto file = out_dir / "run.json";
  std::ifstream in(file);
  if (!in) throw InputError("--restart " + out_dir.string() + ": no run.json there (not an xefg run folder)");
  nlohmann::json j;
  try {
    in >> j;
    return {j.at("scene").get<std::string>(), j.at("overrides").get<std::vector<std::string>>()};
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": unreadable (" + e.what() + ")");
  }
}

}  // namespace xefg
