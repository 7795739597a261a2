#include "framework/study/run_scene.hpp"

#include "framework/core/error.hpp"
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

nlohmann::json run_scene(const Registries& registries, const SceneSource& scene, const std::filesystem::path& out_dir,
                         bool show_progress) {
  const auto& app = scene_app(registries, scene);
  const Parameters params = validate(scene_schema(app), scene);
  std::filesystem::create_directories(out_dir);
  RunContext context{out_dir, scene.file, show_progress};
  nlohmann::json summary;
  Stopwatch clock;
  try {
    summary = app.factory(params, context);
    summary["status"] = "ok";
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    summary["status"] = "failed";
    summary["error"] = e.what();
    summary["timings"] = {{"total_s", clock.elapsed()}};
  }
  summary["app"] = app.name;
  summary["scene"] = scene.file.string();
  summary["inputs"] = params.to_json();
  write_json(out_dir / "summary.json", summary);
  return summary;
}

}  // namespace xefg
