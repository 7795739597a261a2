// Running one scene: find the app it names, validate every key against the app's schema, run
// it, and write DIR/summary.json (inputs echoed, results, timings). A failed run still writes
// summary.json with status "failed" and the diagnostic, so nothing is lost.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "framework/io/scene.hpp"
#include "framework/plugin/registries.hpp"

namespace xefg {

/// The app name of a scene (its top-level `app` key), with file:line errors if missing or
/// unknown.
const Registry<AppRunner>::Entry& scene_app(const Registries& registries, const SceneSource& scene);

/// A run's (or a study's) own output folder, held for the life of the object.
/// Invariants: out_dir is never `/`, $HOME, the current directory or one of its parents, nor a
/// folder holding one of the run's input files (refused even with force); it is locked (flock
/// on the directory) so a second run into it is refused; only files xefg wrote there (listed
/// in its .xefg-manifest) and stale temporaries of the atomic writer are ever cleared.
class RunFolder {
 public:
  /// Creates out_dir if missing and locks it. Unless keep_contents (a restart), the earlier
  /// run's files are set aside (restore_earlier brings them back; otherwise they are deleted
  /// when the folder is released) and files xefg did not write are refused (InputError naming
  /// one) or, with force, deleted. InputError naming the folder for a dangerous target, a file,
  /// a folder that cannot be created, or one in use by another run.
  RunFolder(const std::filesystem::path& out_dir, bool force, bool keep_contents,
            const std::vector<std::filesystem::path>& inputs);
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  ~RunFolder();

  /// Deletes what this run wrote and puts the earlier run's files back (a folder the run
  /// created goes again): for a run refused (bad input found by the app) before it produced a
  /// result.
  void restore_earlier();
  /// Files written into the folder since it was taken (its manifest entries).
  std::size_t files_written() const;

 private:
  std::filesystem::path dir_, aside_;
  bool created_ = false;  // out_dir did not exist before
  int lock_fd_ = -1;
};

/// The keys of every non-finite number in a summary ("errors.l2_rel"), in document order.
std::vector<std::string> non_finite_keys(const nlohmann::json& summary);

/// Validates and runs; writes out_dir/summary.json. Returns the summary (status "ok" or
/// "failed"); rethrows InputError (bad scene) without running. A run whose results hold a
/// non-finite number is "failed", with the keys named. An interrupt (SIGINT, SIGTERM) during
/// the run writes a failed summary before the process ends. out_dir/run.json records the scene
/// file (and a hash of its bytes), the overrides, the --plugin libraries and the inputs, which
/// `xefg run --restart DIR` reads back; restart keeps the folder and tells the app to continue
/// from its checkpoint, and refuses (InputError) a scene whose bytes changed, a plugin of the
/// run not loaded again, and any changed input the app does not declare continuable. A scene
/// naming plugins (`plugins = [...]`) is refused unless each is loaded by --plugin: a scene
/// never loads code. An InputError the app throws leaves the earlier run in place when this
/// run wrote nothing yet, otherwise a failed summary.json with the message.
nlohmann::json run_scene(const Registries& registries, const SceneSource& scene, const std::filesystem::path& out_dir,
                         bool show_progress, bool force = false, const std::vector<std::string>& overrides = {},
                         bool restart = false);

/// What out_dir/run.json recorded: the scene file, a hash of its bytes, the overrides, the
/// plugins loaded by --plugin and the validated inputs (InputError naming the folder when
/// there is no run to restart).
struct RunRecord {
  std::filesystem::path scene_file;
  std::string scene_hash;  // FNV-1a of the scene's bytes, 16 hex digits; "" if not recorded
  std::vector<std::string> overrides;
  std::vector<std::string> plugins;
  nlohmann::json inputs;
};
RunRecord read_run_record(const std::filesystem::path& out_dir);

/// The hash run.json keeps of a scene's bytes: 64-bit FNV-1a as 16 hex digits.
std::string scene_text_hash(std::string_view text);

}  // namespace xefg
