// Runs a scene file through the CLI's path (validation, overrides, the app, summary.json) in a
// folder of its own per test, and expects status "ok" (unless told otherwise): the regression
// tests' driver.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/register_apps.hpp"
#include "framework/core/allocator_tuning.hpp"
#include "framework/core/error.hpp"
#include "framework/study/run_scene.hpp"
#include "tests/support/source_dir.hpp"

namespace xefg::apps {

inline const std::filesystem::path source_dir = xefg::test::source_dir();

/// The folder of the last run() (its CSV and VTK output).
inline std::filesystem::path last_run_folder;

inline Registries& test_registries() {
  static Registries registries = [] {
    keep_freed_blocks();  // as the CLI does (framework/core/allocator_tuning.hpp)
    Registries r;
    register_builtin(r);
    return r;
  }();
  return registries;
}

/// A --set style override, or "!section.key": the key removed from the scene (a test that
/// switches a selector to an alternative without that key, [surface] type without radius).
inline void apply_test_override(SceneSource& scene, const std::string& set) {
  if (set.empty() || set[0] != '!') return apply_override(scene, set);
  const std::size_t dot = set.find('.');
  toml::table* section = scene.table[set.substr(1, dot - 1)].as_table();
  if (dot == std::string::npos || section == nullptr || section->erase(set.substr(dot + 1)) == 0)
    throw std::logic_error("scene has no key " + set.substr(1));
}

inline nlohmann::json run(const std::filesystem::path& scene_file, const std::vector<std::string>& sets = {},
                          bool expect_ok = true) {
  Registries& registries = test_registries();
  SceneSource scene = parse_scene_file(scene_file);
  for (const auto& s : sets) apply_test_override(scene, s);
  std::string name = scene_file.stem().string();
  for (const auto& s : sets) {
    name += '_';
    name += std::to_string(std::hash<std::string>{}(s) % 100000);
  }
  // One folder per test: ctest runs the tests of this file in parallel processes.
  const auto out = std::filesystem::temp_directory_path() / "xefg-solid-tests" /
                   ::testing::UnitTest::GetInstance()->current_test_info()->name() / name;
  std::filesystem::remove_all(out);
  last_run_folder = out;
  nlohmann::json summary = run_scene(registries, scene, out, false);
  if (expect_ok) {
    EXPECT_EQ(summary["status"], "ok") << scene_file << ": " << summary.value("error", "");
  }
  return summary;
}

/// The message of the InputError the scene (with the --set style overrides) raises, or
/// "no InputError".
inline std::string input_error_of(const std::filesystem::path& scene_file, const std::vector<std::string>& sets) {
  SceneSource scene = parse_scene_file(scene_file);
  for (const auto& s : sets) apply_test_override(scene, s);
  try {
    run_scene(test_registries(), scene, std::filesystem::temp_directory_path() / "xefg-input-errors", false);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

/// The bytes of a file (empty when it is missing).
inline std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Continues the run in `folder` from its checkpoint (xefg run --restart), with these overrides.
inline nlohmann::json run_restart(const std::filesystem::path& scene_file, const std::vector<std::string>& sets,
                                  const std::filesystem::path& folder) {
  SceneSource scene = parse_scene_file(scene_file);
  for (const auto& s : sets) apply_test_override(scene, s);
  nlohmann::json summary = run_scene(test_registries(), scene, folder, false, false, sets, true);
  EXPECT_EQ(summary["status"], "ok") << scene_file << ": " << summary.value("error", "");
  return summary;
}

/// A numeric CSV file (a run's cycles.csv, study.csv) as its columns by header name.
inline std::map<std::string, std::vector<double>> read_csv_columns(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::size_t k = 0;
    for (std::string cell; std::getline(row, cell, ','); ++k) columns[names.at(k)].push_back(std::stod(cell));
  }
  return columns;
}

}  // namespace xefg::apps
