#include "framework/study/run_scene.hpp"

#include <fstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "framework/core/binary_io.hpp"
#include "framework/core/error.hpp"
#include "framework/core/parallel.hpp"
#include "framework/core/simd.hpp"
#include "framework/core/suggest.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/checkpoint.hpp"
#include "framework/io/json_file.hpp"
#include "framework/plugin/plugin_loader.hpp"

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
  s.add_string_list("plugins", {},
                    "plugin libraries the scene needs, by file name; each must be loaded with xefg --plugin (a "
                    "scene never loads code)");
  s.extend(app.schema);
  return s;
}

}  // namespace

namespace {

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
  remove_in_flight_temporaries();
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

namespace {

// Bookkeeping names in a run folder: the manifest, and the earlier run set aside.
constexpr const char* aside_name = ".xefg-previous";

// Whether folder is path itself or one of its parents (after resolving symbolic links).
bool holds(const std::filesystem::path& folder, const std::filesystem::path& path) {
  std::error_code ec;
  const auto inner = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) return false;
  const auto relative = inner.lexically_relative(folder);
  return !relative.empty() && *relative.begin() != "..";
}

// The targets no run may clear, even with --force: the root, the home folder, the current
// directory, a folder holding an input of the run; "" when out_dir is none of them.
std::string dangerous_target(const std::filesystem::path& out_dir, const std::vector<std::filesystem::path>& inputs) {
  std::error_code ec;
  const auto folder = std::filesystem::weakly_canonical(std::filesystem::absolute(out_dir, ec), ec);
  if (ec) return {};
  if (folder == folder.root_path()) return "is the root folder";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != 0 && holds(folder, home))
    return "is the home folder or holds it";
  if (holds(folder, std::filesystem::current_path(ec))) return "is the current directory or one of its parents";
  for (const auto& input : inputs)
    if (!input.empty() && holds(folder, input)) return "holds the run's input '" + shown(input.string()) + "'";
  return {};
}

void remove_empty_parents(const std::filesystem::path& root, std::set<std::filesystem::path> dirs) {
  std::error_code ec;
  // Deepest first: a set orders a parent before its children.
  for (auto it = dirs.rbegin(); it != dirs.rend(); ++it)
    for (auto d = *it; d != root && holds(root, d); d = d.parent_path())
      if (!std::filesystem::is_empty(d, ec) || !std::filesystem::remove(d, ec)) break;
}

// A folder of an xefg from before the manifest: its run.json and summary.json are recognised
// (JSON objects naming the scene); everything else there needs --force once.
std::set<std::string> legacy_run_records(const std::filesystem::path& dir) {
  std::set<std::string> out;
  for (const char* name : {"run.json", "summary.json"}) {
    try {
      const auto j = read_json(dir / name);
      if (j.is_object() && j.contains("scene")) out.insert(name);
    } catch (const std::exception&) {
    }
  }
  return out;
}

// The run folder as an absolute path; an empty --out is an input error (not a filesystem one).
std::filesystem::path absolute_run_folder(const std::filesystem::path& out_dir) {
  if (out_dir.empty()) throw InputError("output directory '' is empty; give --out a folder");
  return std::filesystem::absolute(out_dir).lexically_normal();
}

void move_into(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::create_directories(to.parent_path(), ec);
  std::filesystem::rename(from, to, ec);
  if (ec) throw Error("cannot move '" + from.string() + "' to '" + to.string() + "': " + ec.message());
}

}  // namespace

RunFolder::RunFolder(const std::filesystem::path& out_dir, bool force, bool keep_contents,
                     const std::vector<std::filesystem::path>& inputs)
    : dir_(absolute_run_folder(out_dir)) {
  std::error_code ec;
  const std::string named = "output directory '" + shown(out_dir.string()) + "'";
  if (const std::string why = dangerous_target(out_dir, inputs); !why.empty())
    throw InputError(named + " " + why +
                     "; a run clears its --out, so it must be a folder of its own (even "
                     "--force does not clear this one)");
  if (std::filesystem::exists(out_dir, ec) && !std::filesystem::is_directory(out_dir, ec))
    throw InputError(named + " is a file, not a directory; choose another --out");
  created_ = std::filesystem::create_directories(out_dir, ec);
  if (ec) throw InputError(named + " cannot be created: " + ec.message() + "; choose another --out");
  lock_fd_ = ::open(dir_.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (lock_fd_ < 0) throw InputError(named + " cannot be opened: " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    throw InputError(named +
                     " is in use by another xefg run (it holds the folder's lock); wait for it or choose "
                     "another --out");
  }
  try {
    if (!keep_contents) {
      // Ours: the files the manifest lists and the manifests of nested runs (moved aside), and
      // stale temporaries (deleted); anything else is the user's.
      std::set<std::string> listed;
      for (const auto& p : read_manifest(dir_)) listed.insert(p.lexically_normal().string());
      if (!std::filesystem::exists(dir_ / manifest_name, ec)) listed.merge(legacy_run_records(dir_));
      std::vector<std::filesystem::path> ours, stale, foreign;
      std::filesystem::remove_all(dir_ / aside_name, ec);
      for (auto it = std::filesystem::recursive_directory_iterator(dir_, ec);
           !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        const auto status = it->symlink_status(ec);
        if (std::filesystem::is_directory(status)) continue;
        const auto relative = it->path().lexically_relative(dir_);
        const std::string name = it->path().filename().string();
        if (listed.count(relative.string()) != 0 || name == manifest_name)
          ours.push_back(relative);
        else if (std::filesystem::is_regular_file(status) && is_temporary_name(name))
          stale.push_back(relative);
        else
          foreign.push_back(relative);
      }
      if (ec) throw InputError(named + " cannot be read: " + ec.message());
      if (!foreign.empty() && !force)
        throw InputError(named + " holds files that are not an xefg run's (e.g. '" + shown(foreign.front().string()) +
                         "'); a run owns its folder and clears only what xefg wrote there: choose another "
                         "--out, or pass --force to clear it");
      std::set<std::filesystem::path> emptied;
      for (const auto& p : stale) {
        std::filesystem::remove(dir_ / p, ec);
        emptied.insert((dir_ / p).parent_path());
      }
      if (force)
        for (const auto& p : foreign) {
          std::filesystem::remove(dir_ / p, ec);
          emptied.insert((dir_ / p).parent_path());
        }
      if (!ours.empty()) aside_ = dir_ / aside_name;
      for (const auto& p : ours) {
        move_into(dir_ / p, aside_ / p);
        emptied.insert((dir_ / p).parent_path());
      }
      remove_empty_parents(dir_, std::move(emptied));
      const std::size_t cleared = ours.size() + stale.size() + (force ? foreign.size() : 0);
      if (cleared > 0)
        std::cerr << "xefg: cleared the earlier run in " << out_dir.string() << " (" << cleared << " files)\n";
    }
    record_written_files(dir_);
  } catch (...) {
    ::close(lock_fd_);
    throw;
  }
}

RunFolder::~RunFolder() {
  stop_recording_written_files(dir_);
  std::error_code ec;
  if (!aside_.empty()) std::filesystem::remove_all(aside_, ec);
  ::close(lock_fd_);
}

std::size_t RunFolder::files_written() const {
  return files_noted(dir_);
}

void RunFolder::restore_earlier() {
  stop_recording_written_files(dir_);
  std::error_code ec;
  std::set<std::filesystem::path> emptied;
  for (const auto& p : read_manifest(dir_)) {
    std::filesystem::remove(dir_ / p, ec);
    emptied.insert((dir_ / p).parent_path());
  }
  std::filesystem::remove(dir_ / manifest_name, ec);
  remove_empty_parents(dir_, std::move(emptied));
  if (created_) std::filesystem::remove(dir_, ec);  // a folder this run made: gone again if empty
  if (aside_.empty()) return;
  std::vector<std::filesystem::path> saved;
  for (auto it = std::filesystem::recursive_directory_iterator(aside_, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (!it->is_directory(ec)) saved.push_back(it->path().lexically_relative(aside_));
  for (const auto& p : saved) move_into(aside_ / p, dir_ / p);
  std::filesystem::remove_all(aside_, ec);
  aside_.clear();
}

std::vector<std::string> non_finite_keys(const nlohmann::json& summary) {
  std::vector<std::string> out;
  collect_non_finite(summary, "", out);
  return out;
}

namespace {

// A scene may name the plugins it needs (its app may come from one); each must have been
// loaded by --plugin (matched by file name), since nothing is ever loaded because a scene says
// so. Checked before the app is looked up, so the message says what to do; the key's type is
// the schema's to check.
void check_scene_plugins(const SceneSource& scene) {
  const auto* names = scene.table["plugins"].as_array();
  if (names == nullptr) return;
  const auto loaded = loaded_plugins();
  for (const auto& node : *names) {
    const auto name = node.value<std::string>();
    if (!name) continue;
    const auto wanted = std::filesystem::path(*name).filename();
    if (std::any_of(loaded.begin(), loaded.end(), [&](const auto& p) { return p.filename() == wanted; })) continue;
    const auto& at = node.source().begin;
    const std::string where =
        at.line > 0 ? scene.file.string() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column)
                    : "--set plugins";
    throw InputError(where + ": key 'plugins' names the plugin '" + shown(*name) +
                     "', which is not loaded: pass --plugin " + shown(*name) +
                     " (a scene never loads code; plugins come from the command line)");
  }
}

std::vector<std::string> loaded_plugin_paths() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& p : loaded_plugins()) {
    const auto absolute = std::filesystem::weakly_canonical(std::filesystem::absolute(p, ec), ec);
    out.push_back((ec ? p : absolute).string());
  }
  return out;
}

// Leaves of a JSON value by dotted path ("time.end", "block[0].box"), arrays of numbers or
// strings as one leaf.
void flatten_inputs(const nlohmann::json& j, const std::string& prefix, std::map<std::string, nlohmann::json>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten_inputs(*it, prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array() && std::any_of(j.begin(), j.end(), [](const auto& e) { return e.is_object(); })) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten_inputs(j[i], prefix + "[" + std::to_string(i) + "]", out);
    if (j.empty()) out[prefix] = j;
  } else {
    out[prefix] = j;
  }
}

// A restart continues the run as it was: the same scene bytes, the same plugins, and the same
// inputs except those the app declares continuable (end time, step limits, output intervals).
// Checked before the app is looked up (a plugin's app is unknown until it is loaded).
void check_restart_plugins(const RunRecord& record, const std::filesystem::path& out_dir) {
  const auto loaded = loaded_plugin_paths();
  for (const auto& p : record.plugins)
    if (std::find(loaded.begin(), loaded.end(), p) == loaded.end())
      throw InputError("--restart " + shown(out_dir.string()) + ": the run used the plugin '" + shown(p) +
                       "'; pass --plugin " + shown(p) + " again (a restart loads no code by itself)");
}

void check_restart(const RunRecord& record, const Schema& schema, const SceneSource& scene, const Parameters& params,
                   const std::filesystem::path& out_dir) {
  const std::string folder = "--restart " + shown(out_dir.string());
  if (!record.scene_hash.empty() && record.scene_hash != scene_text_hash(scene.text))
    throw InputError(scene.file.string() + ": the scene file changed since the run in " + shown(out_dir.string()) +
                     " started (run.json keeps a hash of its bytes); a restart continues the same physics: restore "
                     "the file, or start a new run");
  if (record.inputs.is_null()) return;
  std::map<std::string, nlohmann::json> before, now;
  flatten_inputs(record.inputs, "", before);
  flatten_inputs(params.to_json(), "", now);
  std::vector<std::string> changed;
  for (const auto& [key, value] : now) {
    const auto it = before.find(key);
    if ((it == before.end() || it->second != value) && !schema.is_continuable(key)) changed.push_back(key);
  }
  for (const auto& [key, value] : before)
    if (now.count(key) == 0 && !schema.is_continuable(key)) changed.push_back(key);
  if (changed.empty()) return;
  // Keys whose value changed come before keys that only appear or vanish (those follow from a
  // changed choice, such as the parameters of another method), so the message names the cause.
  std::stable_partition(changed.begin(), changed.end(),
                        [&](const std::string& key) { return before.count(key) != 0 && now.count(key) != 0; });
  std::string named;
  for (std::size_t i = 0; i < std::min<std::size_t>(changed.size(), 3); ++i) {
    const std::string& key = changed[i];
    const auto it = before.find(key);
    const std::string saved = it == before.end() ? "absent" : shown(it->second.dump());
    const std::string given = now.count(key) != 0 ? shown(now.at(key).dump()) : "absent";
    named += (named.empty() ? "" : ", ") + ("key '" + key + "' = " + given + " (the run's " + saved + ")");
  }
  throw InputError(folder + ": " + named +
                   (changed.size() > 3 ? " and " + std::to_string(changed.size() - 3) + " more" : "") +
                   " differ from the run, and the checkpoint fixes them; a restart may change only continuable "
                   "keys (end times, step limits, output and checkpoint intervals): start a new run to change them");
}

// The app's run, its outcome agreed by every rank of a distributed run (parallel::agree): all
// return, or all throw the same kind of error (serial: what the app threw).
nlohmann::json run_app_agreed(const Registry<AppRunner>::Entry& app, const Parameters& params,
                              const RunContext& context) {
  nlohmann::json summary;
  std::exception_ptr failure;
  try {
    summary = app.factory(params, context);
  } catch (...) {
    failure = std::current_exception();
  }
  parallel::agree(failure);
  return summary;
}

}  // namespace

std::string scene_text_hash(std::string_view text) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(binary::fnv1a_64(text)));
  return buffer;
}

nlohmann::json run_scene(const Registries& registries, const SceneSource& scene, const std::filesystem::path& out_dir,
                         bool show_progress, bool force, const std::vector<std::string>& overrides, bool restart) {
  RunRecord saved;
  if (restart) {
    if (!std::filesystem::is_directory(out_dir))
      throw InputError("--restart " + shown(out_dir.string()) + ": no such run folder");
    saved = read_run_record(out_dir);
    check_restart_plugins(saved, out_dir);
  }
  check_scene_plugins(scene);
  const auto& app = scene_app(registries, scene);
  if (parallel::size() > 1) {
    if (!app.distributed)
      throw InputError("app '" + app.name + "' is not distributed: run it without mpirun, or with -n 1");
    if (restart) throw InputError("--restart " + shown(out_dir.string()) + ": a distributed run does not restart");
  }
  const Schema schema = scene_schema(app);
  const Parameters params = validate(schema, scene);
  if (restart) check_restart(saved, schema, scene, params, out_dir);
  if (parallel::rank() > 0) {
    // The other ranks of a distributed run: the same run, writing nothing (rank 0 writes the
    // folder, run.json and the summary), once rank 0 has its folder.
    parallel::agree(nullptr);
    const nlohmann::json summary = run_app_agreed(app, params, RunContext{out_dir, scene.file, false, false});
    // Rank 0's verdict on the results (non-finite numbers), so every rank exits alike.
    const bool failed = parallel::max(0) != 0;
    return nlohmann::json{{"status", failed ? "failed" : "ok"}};
  }
  // The folder taken and run.json written, or refused: in a distributed run the other ranks
  // wait for that verdict (below) before they start the run's collective steps.
  std::optional<RunFolder> taken;
  std::exception_ptr refused;
  try {
    taken.emplace(out_dir, force, restart, std::vector<std::filesystem::path>{scene.file});
    write_json(out_dir / "run.json", nlohmann::json{{"scene", std::filesystem::absolute(scene.file).string()},
                                                    {"scene_fnv1a64", scene_text_hash(scene.text)},
                                                    {"overrides", overrides},
                                                    {"plugins", loaded_plugin_paths()},
                                                    {"inputs", params.to_json()}});
  } catch (...) {
    refused = std::current_exception();
  }
  parallel::agree(refused);
  RunFolder& folder = *taken;
  // summary.json is the run's even when an interrupt handler writes it.
  note_written_file(out_dir / "summary.json");
  const std::size_t written_before_app = folder.files_written();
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
  record.tmp_path = temporary_sibling(out_dir / "summary.json").string();
  const InterruptGuard guard(record);
  try {
    // The checkpoints the app writes and reads belong to this app and these scene bytes.
    const checkpoint::RunScope checkpoint_run({app.name, scene_text_hash(scene.text)});
    summary = run_app_agreed(app, params, context);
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
    if (parallel::size() > 1) parallel::max(summary["status"] == "ok" ? 0 : 1);  // the other ranks' exit
  } catch (const InputError& e) {
    // Refused before it produced anything: the earlier run stays as it was (a restart keeps
    // its folder as it is). Found after results were written: they stay, beside a failed
    // summary that says why.
    if (restart || folder.files_written() == written_before_app) {
      if (!restart) folder.restore_earlier();
      throw;
    }
    write_json(out_dir / "summary.json", nlohmann::json{{"status", "failed"},
                                                        {"error", e.what()},
                                                        {"app", app.name},
                                                        {"scene", scene.file.string()},
                                                        {"inputs", params.to_json()},
                                                        {"timings", {{"total_s", clock.elapsed()}}}});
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
  if (!in) throw InputError("--restart " + shown(out_dir.string()) + ": no run.json there (not an xefg run folder)");
  nlohmann::json j;
  try {
    in >> j;
    RunRecord r{j.at("scene").get<std::string>(), j.value("scene_fnv1a64", std::string()),
                j.at("overrides").get<std::vector<std::string>>(), j.value("plugins", std::vector<std::string>()),
                j.value("inputs", nlohmann::json())};
    return r;
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": unreadable (" + shown(e.what()) + ")");
  }
}

}  // namespace xefg
