// A scene: a parsed TOML document with its source (for file:line:column messages), command-line
// overrides (`--set key.path=value`), and validation against a Schema into Parameters.
// Invariants: every node of `table` keeps its source location (toml++ drops locations when a
// node is copied, so copying a SceneSource re-parses `text` and replays `overrides`); nodes set
// by an override are reported as "--set <assignment>".
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "framework/io/parameters.hpp"
#include "framework/io/schema.hpp"

namespace xefg {

struct SceneSource {
  /// One applied `--set`: the dotted key path ("method.dilation", "bc[0].value") and the text.
  struct Override {
    std::string path;
    std::string assignment;
  };

  std::filesystem::path file;  // as given; messages print it as is ("scene.toml:12:5")
  toml::table table;
  std::string text;                 // the document as read
  std::vector<Override> overrides;  // in the order applied

  SceneSource() = default;
  SceneSource(const SceneSource& other);
  SceneSource& operator=(const SceneSource& other);
  SceneSource(SceneSource&&) noexcept = default;
  SceneSource& operator=(SceneSource&&) noexcept = default;
  ~SceneSource() = default;
};

/// Reads and parses a scene. InputError for a missing or unreadable file and for malformed
/// TOML ("scene.toml:7:12: malformed TOML: <toml++ description>").
SceneSource parse_scene_file(const std::filesystem::path& file);

/// Parses a scene held in memory; name stands for the file in messages.
SceneSource parse_scene_string(std::string_view text, std::string name);

/// Applies `key.path=value`: the value is a TOML value (number, bool, "string", 'string',
/// [array], {inline table}); unquoted text that is not TOML is taken as a string (so
/// `method.type=fem-q4` works). Missing intermediate tables are created; `bc[1].value=2` sets a
/// key of an existing [[bc]] entry. InputError "--set <assignment>: <why>" when malformed.
void apply_override(SceneSource& scene, std::string_view assignment);

/// Checks the whole scene against schema: unknown keys (with a suggestion), types, ranges,
/// choices, required keys, selector names; fills defaults. Throws one InputError listing every
/// problem found (one per line, in source order), each "file:line:column: ...".
Parameters validate(const Schema& schema, const SceneSource& scene);

}  // namespace xefg
