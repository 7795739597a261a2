// The one checkpoint format of xefg (checkpoint.bin in a run folder), which the SPH and the
// forming runs (quasi-static or explicit dynamics) write and read. On disk: a frame — magic
// "XEFGCKPT", format version (uint32), payload length (uint64), FNV-1a 64 of the payload
// (uint64) — around the payload: a header (the kind of run that wrote it, the app, the hash of
// the scene's bytes, the build id) and named sections (name, byte length, bytes) of records
// (framework/core/binary_io.hpp). Reading verifies the frame, then the header against the
// restart (kind, app, scene), before any section is used; each section is read by name through
// a reader bounded by that section, and a section the reader never takes is refused (finish):
// a checkpoint of another layout never restarts silently. Every refusal is an InputError
// (exit 2) that names the file and the reason. The build id is recorded, not compared: another
// build of the same format version continues the run (bit for bit only with the same build).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "framework/core/binary_io.hpp"

namespace xefg::checkpoint {

/// The format version this build writes and reads: bumped whenever the layout of the header or
/// of any writer's sections changes (versions up to 4 were the per-run formats before this one).
inline constexpr std::uint32_t format_version = 5;

/// What writes a checkpoint: a short name compared on reading, a phrase for messages, and how
/// a run gets a checkpoint (named when there is none).
struct Kind {
  std::string_view name;          ///< "sph", "forming"
  std::string_view what;          ///< "an SPH run", "a forming run"
  std::string_view missing_hint;  ///< "set time.checkpoint_every"
};

/// The run that writes and reads checkpoints now: its app and the hash of its scene's bytes
/// (the hash run.json keeps, framework/study/run_scene.hpp). Empty outside a run (a test that
/// drives a run directly): a field that is empty in the file or here is not compared.
struct RunIdentity {
  std::string app;
  std::string scene_hash;
};
[[nodiscard]] const RunIdentity& current_run();

/// Sets the current run for its lifetime (run_scene, around the app); one run at a time per
/// process, as run_scene and studies run them.
class RunScope {
 public:
  explicit RunScope(RunIdentity run);
  ~RunScope();
  RunScope(const RunScope&) = delete;
  RunScope& operator=(const RunScope&) = delete;

 private:
  RunIdentity previous_;
};

/// The build that writes a checkpoint: the plugin ABI, the compiler and the build type.
[[nodiscard]] std::string build_id();

/// What a checkpoint says of itself.
struct Header {
  std::string kind, what, app, scene_hash, build_id;
};

/// Collects the named sections of a checkpoint and writes the file atomically.
class Writer {
 public:
  /// The header is the kind's and the current run's.
  explicit Writer(const Kind& kind);
  /// Appends section `name` with the records `records` writes; names are unique.
  void section(std::string name, const std::function<void(std::ostream&)>& records);
  void write(const std::filesystem::path& path) const;

 private:
  Header header_;
  std::vector<std::pair<std::string, std::string>> sections_;
};

/// A verified checkpoint whose sections are read by name.
class Reader {
 public:
  /// Opens path and verifies it for a restart of `kind` in the current run: InputError
  /// "restart: no checkpoint <file> (<missing hint>)" when it is missing; one naming the file
  /// when it is no xefg checkpoint, one of an earlier format, of another format version, of
  /// another kind of run, app or scene; "corrupt checkpoint (<why>)" when its length, checksum
  /// or section table is inconsistent.
  Reader(const std::filesystem::path& path, const Kind& kind);

  [[nodiscard]] const Header& header() const { return header_; }
  [[nodiscard]] const std::filesystem::path& file() const { return file_; }
  /// The records of section `name`, bounded by it (read them up with expect_end); each section
  /// is taken once. "corrupt checkpoint (no section '<name>')" when it is absent.
  binary::CheckpointReader section(std::string_view name);
  /// Every section was taken: refuses the first one this build does not read.
  void finish() const;

 private:
  struct Section {
    std::string name;
    std::size_t offset = 0, size = 0;
    bool taken = false;
  };
  std::filesystem::path file_;
  binary::CheckpointReader payload_;  ///< the verified payload: header, section table, sections
  Header header_;
  std::vector<Section> sections_;
};

}  // namespace xefg::checkpoint
