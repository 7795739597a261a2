#include "framework/study/study.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/core/subprocess.hpp"
#include "framework/core/suggest.hpp"
#include "framework/core/timer.hpp"
#include "framework/io/atomic_file.hpp"
#include "framework/io/csv_writer.hpp"
#include "framework/io/json_file.hpp"
#include "framework/io/scene.hpp"
#include "framework/io/vtk_output.hpp"
#include "framework/study/run_scene.hpp"

#ifndef XEFG_SCRIPTS_DIR
#define XEFG_SCRIPTS_DIR "scripts"
#endif

namespace xefg {
namespace {

std::string at(const std::filesystem::path& file, const toml::node& n) {
  return file.string() + ":" + std::to_string(n.source().begin.line) + ":" + std::to_string(n.source().begin.column) +
         ": ";
}

std::string toml_text(const toml::node& n) {
  std::ostringstream os;
  n.visit([&os](const auto& v) { os << v; });
  return os.str();
}

void flatten(const nlohmann::json& j, const std::string& prefix, std::vector<std::pair<std::string, double>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it.key() == "inputs") continue;
    if (it->is_object()) {
      flatten(*it, key, out);
    } else if (it->is_number()) {
      out.emplace_back(key, it->get<double>());
    }
  }
}

struct Variant {
  std::string label;
  std::vector<std::string> overrides;
  std::vector<std::string> override_where;  ///< "study.toml:12:9: " of each override
  std::vector<std::pair<std::string, std::vector<std::string>>> levels;
  std::vector<std::string> level_where;  ///< "study.toml:4:1: " of each level key
  std::size_t n_levels = 1;
};

// Limits that keep a study's folders and its run count sane (documented in README.md).
constexpr std::size_t max_label_length = 64;
constexpr std::size_t max_runs = 10000;

// Where in the study file the override a sub-run's InputError names was written: the
// variant's `set` entry or the level key ("study.toml:7:8: "), or "" when none.
std::string override_location(const Variant& var, const std::string& message) {
  for (std::size_t i = 0; i < var.overrides.size(); ++i)
    if (message.find("--set " + shown(var.overrides[i])) != std::string::npos) return var.override_where[i];
  for (std::size_t i = 0; i < var.levels.size(); ++i)
    if (message.find("--set " + var.levels[i].first + "=") != std::string::npos) return var.level_where[i];
  return {};
}

struct Row {
  std::string variant, status, error;
  int level;
  std::vector<std::pair<std::string, double>> values;
  [[nodiscard]] double get(const std::string& k) const {
    for (const auto& [key, v] : values)
      if (key == k) return v;
    return std::nan("");
  }
};

/// A study file read and checked: the base scene, the chart's settings, the variants with
/// their levels. The parsed file stays here: the errors of later stages name its nodes.
struct StudySpec {
  std::filesystem::path file;
  SceneSource source;
  std::filesystem::path base_scene;
  std::string title, x_extra;
  std::vector<std::string> y_keys;
  double target = 0.0;  ///< report each variant's interpolated cost to reach it (0: none)
  std::vector<Variant> variants;
  std::size_t total_runs = 0;
  [[nodiscard]] const toml::table& table() const { return source.table; }
};

void check_study_keys(const std::filesystem::path& file, const toml::table& t) {
  static const char* known[] = {"scene", "title", "y", "x_extra", "levels", "variant", "target"};
  for (const auto& [key, node] : t) {
    bool ok = false;
    for (const char* k : known) ok = ok || key.str() == k;
    if (!ok)
      throw InputError(at(file, node) + "unknown key '" + shown(key.str()) +
                       "' in a study; known: scene, title, y, x_extra, levels, variant, target");
  }
  if (!t["scene"].value<std::string>())
    throw InputError(file.string() + ": missing required key 'scene' (base scene, relative to the study file)");
  auto require_type = [&](const char* key, bool ok, const char* what) {
    if (t[key] && !ok) throw InputError(at(file, *t.get(key)) + "key '" + key + "' must be " + what);
  };
  require_type("title", t["title"].is_string(), "a string");
  require_type("x_extra", t["x_extra"].is_string(), "a string (a level key)");
  require_type("target", t["target"].is_number(), "a positive number");
  require_type("levels", t["levels"].is_table(), "a table of zipped lists ([levels])");
  require_type("variant", t["variant"].is_array_of_tables(), "an array of tables ([[variant]])");
  if (const auto* y = t["y"].as_array()) {
    if (y->empty() || !y->is_homogeneous(toml::node_type::string))
      throw InputError(at(file, *y) + "key 'y' must be a non-empty array of summary keys (strings)");
  } else {
    require_type("y", false, "an array of summary keys (strings)");
  }
  if (const auto* target_node = t.get("target"); target_node && !(t["target"].value_or(0.0) > 0.0))
    throw InputError(at(file, *target_node) + "key 'target' must be > 0");
}

// Levels: zipped lists, global or per variant (a variant's own [variant.levels] replaces
// the global table, so cheap and expensive methods can sweep different resolutions).
using Levels = std::vector<std::pair<std::string, std::vector<std::string>>>;

Levels read_levels(const std::filesystem::path& file, const toml::table& levels, const std::string& prefix,
                   std::size_t& n, std::vector<std::string>& where) {
  Levels out;
  n = 0;
  where.clear();
  for (const auto& [key, node] : levels) {
    const auto* arr = node.as_array();
    const std::string name = prefix + std::string(key.str());
    if (!arr || arr->empty()) throw InputError(at(file, node) + name + " must be a non-empty array");
    if (n && arr->size() != n)
      throw InputError(at(file, node) + name + " has " + std::to_string(arr->size()) +
                       " values, the other level keys " + std::to_string(n) + " (levels are zipped)");
    n = arr->size();
    std::vector<std::string> values;
    for (const auto& v : *arr) values.push_back(toml_text(v));
    out.emplace_back(std::string(key.str()), std::move(values));
    where.push_back(at(file, node));
  }
  return out;
}

/// InputError unless a variant's label can name a run folder and is new.
void check_variant_label(const std::filesystem::path& file, const toml::node& label_node, const std::string& label,
                         const std::vector<Variant>& earlier) {
  if (label.size() > max_label_length)
    throw InputError(at(file, label_node) + "variant label '" + shown(label) + "' is longer than " +
                     std::to_string(max_label_length) + " characters (it names a run folder)");
  const bool label_ok =
      !label.empty() && label.front() != '.' &&
      label.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") == std::string::npos;
  if (!label_ok)
    throw InputError(at(file, label_node) + "variant label '" + shown(label) +
                     "' names a run folder: use letters, digits, '.', '_' and '-' (not starting with '.')");
  for (const auto& other : earlier)
    if (other.label == label)
      throw InputError(at(file, label_node) + "variant label '" + label +
                       "' is used twice; labels name run folders and chart lines");
}

/// One [[variant]]: its label, its overrides and its levels (its own, else the global ones).
Variant read_variant(const std::filesystem::path& file, const toml::node& v, const std::vector<Variant>& earlier,
                     const Variant& global) {
  const auto* vt = v.as_table();
  if (!vt) throw InputError(at(file, v) + "each [[variant]] must be a table");
  for (const auto& [key, node] : *vt)
    if (key.str() != "label" && key.str() != "set" && key.str() != "levels")
      throw InputError(at(file, node) + "unknown key '" + shown(key.str()) + "' in [[variant]]" +
                       did_you_mean_suffix(key.str(), {"label", "set", "levels"}) + "; known: label, set, levels");
  Variant var;
  var.label = (*vt)["label"].value_or(std::string("variant") + std::to_string(earlier.size()));
  check_variant_label(file, (*vt)["label"] ? *vt->get("label") : v, var.label, earlier);
  if ((*vt)["set"] && !(*vt)["set"].is_array())
    throw InputError(at(file, *vt->get("set")) + "key 'set' must be an array of \"key=value\" strings");
  if (const auto* set = (*vt)["set"].as_array())
    for (const auto& s : *set) {
      const auto text = s.value<std::string>();
      if (!text) throw InputError(at(file, s) + "each entry of 'set' must be a \"key=value\" string");
      var.overrides.push_back(*text);
      var.override_where.push_back(at(file, s));
    }
  if (const auto* own = (*vt)["levels"].as_table()) {
    var.levels = read_levels(file, *own, "variant." + var.label + ".levels.", var.n_levels, var.level_where);
  } else {
    var.levels = global.levels;
    var.level_where = global.level_where;
    var.n_levels = global.n_levels;
  }
  return var;
}

/// The variants (one "base" variant when there is none) and the run count (at most max_runs).
void read_variants(StudySpec& spec) {
  const toml::table& t = spec.table();
  Variant global{"base", {}, {}, {}, {}, 1};
  if (const auto* levels = t["levels"].as_table()) {
    if (levels->empty())
      throw InputError(at(spec.file, *levels) + "[levels] is empty: give zipped lists, e.g. \"mesh.nx\" = [8, 16]");
    global.levels = read_levels(spec.file, *levels, "levels.", global.n_levels, global.level_where);
  }
  if (const auto* arr = t["variant"].as_array())
    for (const auto& v : *arr) spec.variants.push_back(read_variant(spec.file, v, spec.variants, global));
  if (spec.variants.empty()) spec.variants.push_back(std::move(global));
  if (!spec.x_extra.empty()) {
    bool found = false;
    for (const auto& var : spec.variants)
      for (const auto& [key, values] : var.levels) found = found || key == spec.x_extra;
    if (!found)
      throw InputError(at(spec.file, *t.get("x_extra")) + "x_extra '" + shown(spec.x_extra) + "' is not a level key");
  }
  for (const auto& var : spec.variants) spec.total_runs += var.n_levels;
  if (spec.total_runs > max_runs)
    throw InputError((t.get("levels") ? at(spec.file, *t.get("levels")) : spec.file.string() + ": ") +
                     "the study has " + std::to_string(spec.total_runs) + " runs (variants x levels), " +
                     "more than the limit of " + std::to_string(max_runs) + "; split it into smaller studies");
}

StudySpec read_study(const std::filesystem::path& study_file) {
  StudySpec spec{study_file, parse_scene_file(study_file), {}, {}, {}, {}, 0.0, {}, 0};
  const toml::table& t = spec.table();
  check_study_keys(study_file, t);
  spec.base_scene = study_file.parent_path() / *t["scene"].value<std::string>();
  spec.title = t["title"].value_or(std::string(study_file.stem().string()));
  if (const auto* arr = t["y"].as_array()) {
    for (const auto& v : *arr) spec.y_keys.push_back(v.value_or(std::string{}));
  } else {
    spec.y_keys = {"errors.energy_rel"};
  }
  spec.x_extra = t["x_extra"].value_or(std::string{});
  spec.target = t["target"].value_or(0.0);
  read_variants(spec);
  return spec;
}

/// The base scene with the command line's, the variant's and the level's overrides.
SceneSource level_scene(const StudySpec& spec, const std::vector<std::string>& extra_overrides, const Variant& var,
                        std::size_t level, bool first_run, RunFolder& folder, Row& row) {
  SceneSource scene = parse_scene_file(spec.base_scene);
  for (const auto& o : extra_overrides) apply_override(scene, o);
  for (std::size_t i = 0; i < var.overrides.size(); ++i) {
    try {
      apply_override(scene, var.overrides[i]);
    } catch (const InputError& e) {
      if (first_run) folder.restore_earlier();
      throw InputError(var.override_where[i] + "[[variant]] '" + var.label + "', set: " + e.what());
    }
  }
  for (const auto& [key, values] : var.levels) {
    apply_override(scene, key + "=" + values[level]);
    row.values.emplace_back("level." + key, std::atof(values[level].c_str()));
  }
  return scene;
}

/// A y key the first good run does not report is a typo: say so before the other runs.
void check_first_good_run(const StudySpec& spec, const StudyResult& result, const Row& row, const Variant& var,
                          std::size_t level) {
  if (row.status != "ok" || result.n_runs != result.n_failed + 1 || spec.total_runs <= 1) return;
  for (const auto& y : spec.y_keys)
    if (std::isnan(row.get(y))) {
      std::vector<std::string> keys;
      for (const auto& [k, v] : row.values) keys.push_back(k);
      throw InputError(at(spec.file, *spec.table().get("y")) + "y key '" + shown(y) +
                       "' is in no run's summary (not in the first good run's, " + var.label + " level " +
                       std::to_string(level) + "; checked before the other runs)" + did_you_mean_suffix(y, keys));
    }
}

/// One run of the study: its folder runs/<label>-<level>, its row of summary values.
Row run_level(const Registries& registries, const StudySpec& spec, const std::filesystem::path& out_dir,
              const std::vector<std::string>& extra_overrides, const Variant& var, std::size_t level, RunFolder& folder,
              StudyResult& result) {
  Row row{var.label, "ok", "", static_cast<int>(level), {}};
  const SceneSource scene = level_scene(spec, extra_overrides, var, level, result.n_runs == 0, folder, row);
  const auto dir = out_dir / "runs" / (var.label + "-" + std::to_string(level));
  nlohmann::json summary;
  try {
    summary = run_scene(registries, scene, dir, false, true);
  } catch (const InputError& e) {
    if (result.n_runs == 0) folder.restore_earlier();
    const std::string where = override_location(var, e.what());
    throw InputError((where.empty() ? spec.file.string() + ": " : where) + "[[variant]] '" + var.label + "', level " +
                     std::to_string(level) + " (base scene " + spec.base_scene.string() + "): " + e.what());
  }
  flatten(summary, "", row.values);
  row.status = summary.value("status", "ok");
  if (summary.contains("error")) row.error = summary["error"].get<std::string>();
  ++result.n_runs;
  if (row.status != "ok") ++result.n_failed;
  check_first_good_run(spec, result, row, var, level);
  return row;
}

/// Every variant at every level, with a progress line per run.
std::vector<Row> run_all_levels(const Registries& registries, const StudySpec& spec,
                                const std::filesystem::path& out_dir, const std::vector<std::string>& extra_overrides,
                                bool show_progress, RunFolder& folder, StudyResult& result) {
  std::vector<Row> rows;
  Stopwatch clock;
  for (const auto& var : spec.variants)
    for (std::size_t level = 0; level < var.n_levels; ++level) {
      Row row = run_level(registries, spec, out_dir, extra_overrides, var, level, folder, result);
      if (show_progress) {
        const double elapsed = clock.elapsed();
        const double eta = elapsed / result.n_runs * (static_cast<double>(spec.total_runs) - result.n_runs);
        std::cerr << "[" << result.n_runs << "/" << spec.total_runs << "] " << var.label << " level " << level << ": "
                  << row.status << "  elapsed " << std::fixed << std::setprecision(1) << elapsed << " s, ETA " << eta
                  << " s\n";
      }
      rows.push_back(std::move(row));
    }
  return rows;
}

/// study.csv: fixed leading columns, then every numeric field in order of first appearance
/// (returned).
std::vector<std::string> write_study_csv(const std::vector<Row>& rows, const std::filesystem::path& path) {
  std::vector<std::string> columns = {"variant", "level", "status", "error"};
  std::vector<std::string> numeric;
  for (const auto& r : rows)
    for (const auto& [k, v] : r.values)
      if (std::find(numeric.begin(), numeric.end(), k) == numeric.end()) numeric.push_back(k);
  columns.insert(columns.end(), numeric.begin(), numeric.end());
  CsvTable csv(columns);
  for (const auto& r : rows) {
    std::vector<std::string> cells = {r.variant, std::to_string(r.level), r.status, r.error};
    for (const auto& k : numeric) {
      const double v = r.get(k);
      cells.push_back(std::isnan(v) ? "" : format_number(v));
    }
    csv.add_row(std::move(cells));
  }
  csv.write(path);
  return numeric;
}

/// One ParaView series per variant: the runs' .vtu files with the level as the "time", so
/// ParaView steps through the refinements (or distortions) of one method.
void write_variant_series(const std::vector<Variant>& variants, const std::filesystem::path& out_dir) {
  for (const auto& var : variants) {
    PvdSeries series(out_dir / (var.label + ".pvd"));
    for (std::size_t level = 0; level < var.n_levels; ++level) {
      const auto dir = out_dir / "runs" / (var.label + "-" + std::to_string(level));
      if (!std::filesystem::is_directory(dir)) continue;
      for (const auto& f : std::filesystem::directory_iterator(dir))
        if (f.path().extension() == ".vtu") series.add(static_cast<double>(level), f.path());
    }
    if (series.size() > 0) series.write();
  }
}

/// A y key no run reports is a mistake in the study file (the rates would all be NaN).
void check_y_keys_reported(const StudySpec& spec, const std::vector<Row>& rows, const StudyResult& result,
                           const std::vector<std::string>& numeric) {
  for (const auto& y : spec.y_keys) {
    bool seen = false;
    for (const auto& r : rows) seen = seen || !std::isnan(r.get(y));
    if (!seen && result.n_failed < result.n_runs)
      throw InputError(at(spec.file, *spec.table().get("y")) + "y key '" + shown(y) + "' is in no run's summary" +
                       did_you_mean_suffix(y, numeric) + "; study.csv lists the keys");
  }
}

/// Rates per variant and quantity, in terms of h when the app reports it, else dofs; the cost
/// to reach the target error, log-log interpolated between the bracketing levels.
nlohmann::json study_rates(const StudySpec& spec, const std::vector<Row>& rows, StudyResult& result) {
  nlohmann::json rates_json = nlohmann::json::object();
  for (const auto& var : spec.variants)
    for (const auto& y : spec.y_keys) {
      std::vector<double> h, e;
      for (const auto& r : rows) {
        if (r.variant != var.label || r.status != "ok") continue;
        double hv = r.get("h");
        if (std::isnan(hv)) hv = std::pow(r.get("dofs"), -0.5);
        h.push_back(hv);
        e.push_back(r.get(y));
      }
      StudyRates sr{var.label, y, observed_rates(h, e)};
      rates_json[var.label][y] = sr.rates;
      result.rates.push_back(std::move(sr));
    }
  if (!(spec.target > 0.0) || spec.y_keys.empty()) return rates_json;
  for (const auto& var : spec.variants) {
    std::vector<std::pair<double, double>> pts;  // (time, error) in level order
    for (const auto& r : rows)
      if (r.variant == var.label && r.status == "ok") {
        // The cost axis: setup + assembly + solve (error norms and output apart) where the
        // app reports it, else the whole run.
        const double compute = r.get("timings.compute_s");
        pts.emplace_back(std::isnan(compute) ? r.get("timings.total_s") : compute, r.get(spec.y_keys[0]));
      }
    const double t_target = time_to_target(pts, spec.target);
    rates_json[var.label]["time_to_target_s"] = std::isnan(t_target) ? nlohmann::json() : nlohmann::json(t_target);
    result.time_to_target.emplace_back(var.label, t_target);
  }
  rates_json["target"] = {{"quantity", spec.y_keys[0]}, {"value", spec.target}};
  return rates_json;
}

/// Chart: matplotlib through the plot script; a missing matplotlib is reported, the data stay.
void draw_chart(const StudySpec& spec, const std::filesystem::path& out_dir, StudyResult& result) {
  result.chart = out_dir / "work_precision.png";
  std::vector<std::string> argv = {chart_python(), std::string(XEFG_SCRIPTS_DIR) + "/plot_work_precision.py",
                                   "--csv",        result.csv.string(),
                                   "--out",        result.chart.string(),
                                   "--title",      spec.title};
  for (const auto& y : spec.y_keys) argv.insert(argv.end(), {"--y", y});
  if (!spec.x_extra.empty()) argv.insert(argv.end(), {"--x-extra", "level." + spec.x_extra});
  const int status = run_program(argv);
  result.chart_written = status == 0 && std::filesystem::exists(result.chart);
  if (result.chart_written) note_written_file(result.chart);
  if (!result.chart_written)
    std::cerr << "xefg study: the chart could not be drawn (" << argv[0] << " " << argv[1] << " exited with " << status
              << "); study.csv and rates.json are written\n";
}

}  // namespace

std::vector<double> observed_rates(const std::vector<double>& h, const std::vector<double>& e) {
  std::vector<double> r;
  for (std::size_t i = 0; i + 1 < std::min(h.size(), e.size()); ++i)
    // No refinement between the levels (e.g. a distortion sweep): no rate.
    r.push_back(h[i] == h[i + 1] ? std::nan("") : std::log(e[i] / e[i + 1]) / std::log(h[i] / h[i + 1]));
  return r;
}

double time_to_target(const std::vector<std::pair<double, double>>& pts, double target) {
  if (!pts.empty() && pts.front().second <= target) return pts.front().first;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const auto [t0, e0] = pts[i];
    const auto [t1, e1] = pts[i + 1];
    if (e0 >= target && e1 <= target && e0 > e1) {
      const double f = std::log(e0 / target) / std::log(e0 / e1);
      return std::exp(std::log(t0) + f * (std::log(t1) - std::log(t0)));
    }
  }
  return std::nan("");
}

std::string chart_python() {
  if (const char* p = std::getenv("PYTHON"); p && *p) return p;
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

StudyResult run_study(const Registries& registries, const std::filesystem::path& study_file,
                      const std::filesystem::path& out_dir, const std::vector<std::string>& extra_overrides,
                      bool show_progress, bool force) {
  const StudySpec spec = read_study(study_file);
  RunFolder folder(out_dir, force, false, {study_file, spec.base_scene});
  StudyResult result;
  const std::vector<Row> rows =
      run_all_levels(registries, spec, out_dir, extra_overrides, show_progress, folder, result);
  result.csv = out_dir / "study.csv";
  const std::vector<std::string> numeric = write_study_csv(rows, result.csv);
  write_variant_series(spec.variants, out_dir);
  check_y_keys_reported(spec, rows, result, numeric);
  write_json(out_dir / "rates.json", study_rates(spec, rows, result));
  draw_chart(spec, out_dir, result);
  return result;
}

}  // namespace xefg
