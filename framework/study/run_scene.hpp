// Running one scene: find the app it names, validate every key against the app's schema, run
// it, and write DIR/summary.json (inputs echoed, results, timings). A failed run still writes
// summary.json with status "failed" and the diagnostic, so nothing is lost.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "framework/io/scene.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

/// The app name of a scene (its top-level `app` key), with file:line errors if missing or
/// unknown.
const Registry<AppRunner>::Entry& scene_app(const Registries& registries, const SceneSource& scene);

/// Validates and runs; writes out_dir/summary.json. Returns the summary (status "ok" or
/// "failed"); rethrows InputError (bad scene) without running.
nlohmann::json run_scene(const Registries& registries, const SceneSource& scene, const std::filesystem::path& out_dir,
                         bool show_progress);

}  // namespace xefg
