// Atomic file output: a result file is written to a temporary sibling in the same directory and
// renamed onto its final name only once it is complete, so a crash or an exception never leaves
// a half-written result (readers see the old file or the new one). Protects against a killed
// process, not against power loss (no fsync). Parent directories are created when missing.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>

namespace xefg {

/// A fresh temporary name next to path: `dir/.name.tmp.<pid>.<counter>`. Unique within this
/// process (thread-safe counter) and across processes (pid); the file is not created.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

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
