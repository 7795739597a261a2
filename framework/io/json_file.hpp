// JSON files (summaries, reference data): written atomically, pretty printed with two-space
// indentation and a final newline. NaN and ±inf have no JSON spelling: they are written as
// null, so a reader must treat null in a numeric field as "not a finite number".
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace xefg {

/// Writes value to path atomically (see write_file_atomically). Non-finite numbers become
/// null; invalid UTF-8 in strings is replaced by U+FFFD rather than failing the write.
void write_json(const std::filesystem::path& path, const nlohmann::json& value);

/// Parses the JSON file at path; throws Error naming the file (and, for a parse error, the
/// line and column) if it cannot be opened or is not valid JSON.
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace xefg
