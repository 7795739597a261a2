// Atomic file output: a result file is written to a temporary sibling in the same directory and
// renamed onto its final name only once it is complete, so a crash or an exception never leaves
// a half-written result (readers see the old file or the new one). Protects against a killed
// process, not against power loss (no fsync). Parent directories are created when missing.
// Every temporary in flight sits in an async-signal-safe slot, so an interrupt handler can
// remove it before _exit; every completed file is noted in the manifest of each output folder
// being recorded (record_written_files), so a later run clears only what xefg wrote.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string_view>
#include <vector>

namespace xefg {

/// A fresh temporary name next to path: `dir/.name.tmp.<pid>.<counter>`. Unique within this
/// process (thread-safe counter) and across processes (pid); the file is not created.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

/// Whether a file name is one of temporary_sibling's: `.name.tmp.<pid>` or `.name.tmp.<pid>.<k>`.
bool is_temporary_name(std::string_view file_name);

/// Removes every temporary the writers below have in flight (the file may not exist yet or
/// any more). Async-signal-safe: for an interrupt handler, just before _exit.
void remove_in_flight_temporaries() noexcept;

/// The manifest file of an output folder: one path per line, relative to the folder.
inline constexpr const char* manifest_name = ".xefg-manifest";

/// Starts noting, in folder/.xefg-manifest (appended, each file once), every file the writers
/// below complete inside folder, until stop_recording_written_files(folder). Folders may nest
/// (a study and its runs): a file is noted in every folder being recorded that holds it.
void record_written_files(const std::filesystem::path& folder);
void stop_recording_written_files(const std::filesystem::path& folder);

/// Notes a file another program wrote (a chart by a Python script) as written by this run.
void note_written_file(const std::filesystem::path& path);

/// How many files have been noted in folder's manifest since recording started (0 when it
/// is not being recorded).
std::size_t files_noted(const std::filesystem::path& folder);

/// The relative paths listed in folder/.xefg-manifest (empty when there is none).
std::vector<std::filesystem::path> read_manifest(const std::filesystem::path& folder);

/// Creates the parent directory of path (and its parents) if missing; throws Error otherwise.
void create_parent_directories(const std::filesystem::path& path);

/// Writes path atomically: write(stream) fills a temporary sibling (binary mode), which is
/// flushed, checked and renamed onto path. On any failure, including an exception from write,
/// the temporary is removed, path is left untouched and the exception propagates (I/O failures
/// as Error naming the path and the system's reason).
void write_file_atomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

/// Moves a complete temporary file onto final_path (an atomic rename within one directory).
/// For libraries that write files themselves (VTK). On failure removes tmp and throws Error.
void rename_atomically_from(const std::filesystem::path& tmp, const std::filesystem::path& final_path);

/// Lets a third-party writer fill a temporary sibling of path by name, then renames it onto
/// path. write(tmp) must create the file or throw; on an exception the temporary is removed.
void write_via_temporary(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path& tmp)>& write);

}  // namespace xefg
