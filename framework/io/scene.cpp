#include "framework/io/scene.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

namespace {

std::string node_type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "table";
    case toml::node_type::array:
      return "array";
    case toml::node_type::string:
      return "string";
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "floating-point number";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::date:
      return "date";
    case toml::node_type::time:
      return "time";
    case toml::node_type::date_time:
      return "date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

// "an integer", "a table": for sentences.
std::string with_article(const std::string& noun) {
  return (std::string_view("aeiou").find(noun.front()) != std::string_view::npos ? "an " : "a ") + noun;
}

std::string join_path(const std::string& path, std::string_view name) {
  return path.empty() ? std::string(name) : path + "." + std::string(name);
}

bool starts_with_path(const std::string& path, const std::string& prefix) {
  if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) return false;
  return path[prefix.size()] == '.' || path[prefix.size()] == '[';
}

// Units in messages; "1" (dimensionless) is left out.
bool has_units(const ParamSpec& spec) {
  return !spec.units.empty() && spec.units != "1";
}

std::string parenthesis(const ParamSpec& spec) {
  std::string inside = spec.description;
  if (has_units(spec)) inside += (inside.empty() ? "" : ", ") + spec.units;
  return inside.empty() ? std::string() : " (" + inside + ")";
}

std::string units_suffix(const ParamSpec& spec) {
  return has_units(spec) ? " " + spec.units : std::string();
}

toml::table parse_toml(std::string_view text, const std::string& name) {
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text, std::string_view(name));
  } catch (const toml::parse_error& e) {
    throw InputError(name + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": malformed TOML: " + std::string(e.description()));
  }
#else
  toml::parse_result result = toml::parse(text, std::string_view(name));
  if (!result) {
    const auto& e = result.error();
    throw InputError(name + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": malformed TOML: " + std::string(e.description()));
  }
  return std::move(result).table();
#endif
}

// --- validation -----------------------------------------------------------------------------

class Validator {
 public:
  explicit Validator(const SceneSource& scene) : scene_(scene), file_(scene.file.string()) {}

  Parameters run(const Schema& schema) {
    Parameters result = table(schema, &scene_.table, "", file_, nullptr);
    if (!issues_.empty()) {
      std::stable_sort(issues_.begin(), issues_.end(), [](const Issue& a, const Issue& b) {
        if (a.rank != b.rank) return a.rank < b.rank;
        if (a.line != b.line) return a.line < b.line;
        return a.column < b.column;
      });
      std::string message;
      for (const auto& issue : issues_) message += (message.empty() ? "" : "\n") + issue.message;
      throw InputError(message);
    }
    return result;
  }

 private:
  // rank orders the messages: file locations by line, then overrides, then missing keys.
  struct Location {
    std::string text;
    int rank = 2;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
  };
  struct Issue {
    int rank;
    std::uint32_t line;
    std::uint32_t column;
    std::string message;
  };
  struct Selection {
    const std::string& key;
    std::string name;
    const toml::node* node;  // null when defaulted
  };

  const SceneSource::Override* override_for(const std::string& path, bool descendants) const {
    const SceneSource::Override* best = nullptr;
    for (const auto& o : scene_.overrides) {
      const bool covers = o.path == path || starts_with_path(path, o.path);
      if ((covers || (descendants && starts_with_path(o.path, path))) &&
          (best == nullptr || o.path.size() >= best->path.size()))
        best = &o;
    }
    return best;
  }

  Location locate(const toml::source_region& source, const std::string& path) const {
    if (const auto* o = override_for(path, false)) return {"--set " + shown(o->assignment), 1, 0, 0};
    if (source.begin.line > 0)
      return {file_ + ":" + std::to_string(source.begin.line) + ":" + std::to_string(source.begin.column), 0,
              source.begin.line, source.begin.column};
    // A table created by an override of one of its keys.
    if (const auto* o = override_for(path, true)) return {"--set " + shown(o->assignment), 1, 0, 0};
    return {file_, 2, 0, 0};
  }

  void report(const Location& where, const std::string& message) {
    issues_.push_back({where.rank, where.line, where.column, where.text + ": " + message});
  }
  void report_missing(const std::string& what) { issues_.push_back({3, 0, 0, file_ + ": missing required " + what}); }
  void type_error(const toml::node& node, const std::string& key_path, const std::string& expected) {
    report(locate(node.source(), key_path),
           "key '" + key_path + "' must be " + expected + ", got " + node_type_name(node));
  }

  // One table: unknown keys, then every parameter of the schema in declaration order.
  Parameters table(const Schema& schema, const toml::table* tbl, const std::string& path, std::string where,
                   const Selection* selection) {
    detail::ParametersBuilder builder(path, std::move(where));
    if (selection != nullptr) {
      builder.set_selected(selection->name);
      const std::string key_path = join_path(path, selection->key);
      builder.add_value(selection->key, ParamType::String, selection->name,
                        selection->node ? locate(selection->node->source(), key_path).text : file_,
                        selection->node != nullptr);
    }
    if (tbl != nullptr) {
      for (auto&& [key, node] : *tbl) {
        const std::string name(key.str());
        if ((selection != nullptr && name == selection->key) || schema.find(name) != nullptr) continue;
        std::vector<std::string> known;
        if (selection != nullptr) known.push_back(selection->key);
        for (auto& n : schema.names()) known.push_back(std::move(n));
        const std::string label = path.empty() ? "at top level" : "in [" + path + "]";
        const std::string known_text =
            known.empty() ? " (this table takes no keys)" : " (known: " + join_names(known) + ")";
        report(locate(key.source(), join_path(path, name)),
               "unknown key '" + shown(name) + "' " + label + did_you_mean_suffix(name, known) + known_text);
      }
    }
    for (const ParamSpec& spec : schema.params()) {
      const toml::node* node = tbl != nullptr ? tbl->get(spec.name) : nullptr;
      if (spec.type == ParamType::Table)
        table_parameter(spec, node, path, builder);
      else
        value_parameter(spec, node, path, builder);
    }
    return std::move(builder).build();
  }

  void value_parameter(const ParamSpec& spec, const toml::node* node, const std::string& path,
                       detail::ParametersBuilder& builder) {
    const std::string key_path = join_path(path, spec.name);
    if (node == nullptr) {
      if (spec.required) report_missing("key '" + key_path + "'" + parenthesis(spec));
      builder.add_value(spec.name, spec.type, spec.default_value, file_, false);
      return;
    }
    std::optional<ParamValue> value = convert(spec, *node, key_path);
    if (value) builder.add_value(spec.name, spec.type, std::move(value), locate(node->source(), key_path).text, true);
  }

  std::optional<double> number(const ParamSpec& spec, const toml::node& node, const std::string& key_path) {
    double x = 0.0;
    if (const auto* f = node.as_floating_point())
      x = f->get();
    else if (const auto* i = node.as_integer())
      x = static_cast<double>(i->get());
    else {
      type_error(node, key_path, "a number (double)");
      return std::nullopt;
    }
    if (!std::isfinite(x)) {
      report(locate(node.source(), key_path), "key '" + key_path + "' must be a finite number, got " +
                                                  (std::isnan(x) ? "nan"
                                                   : x > 0       ? "inf"
                                                                 : "-inf"));
      return std::nullopt;
    }
    if (!check_range(spec, node, key_path, x, format_value(x))) return std::nullopt;
    return x;
  }

  bool check_range(const ParamSpec& spec, const toml::node& node, const std::string& key_path, double x,
                   const std::string& shown) {
    if (in_range(spec, x)) return true;
    report(locate(node.source(), key_path),
           "key '" + key_path + "' = " + shown + " is out of range " + format_range(spec) + units_suffix(spec));
    return false;
  }

  std::optional<std::string> string(const ParamSpec& spec, const toml::node& node, const std::string& key_path) {
    const auto* s = node.as_string();
    if (s == nullptr && spec.expression && (node.is_integer() || node.is_floating_point())) {
      const double x =
          node.is_integer() ? static_cast<double>(node.as_integer()->get()) : node.as_floating_point()->get();
      if (!std::isfinite(x)) {
        report(locate(node.source(), key_path), "key '" + key_path + "' must be finite, got " + format_value(x));
        return std::nullopt;
      }
      std::array<char, 32> buffer{};
      const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
      return std::string(buffer.data(), end.ptr);
    }
    if (s == nullptr) {
      type_error(node, key_path, spec.expression ? "a number or an expression string" : "a string");
      return std::nullopt;
    }
    const std::string& value = s->get();
    const std::vector<std::string> choices = allowed_choices(spec);
    if (!choices.empty() && std::find(choices.begin(), choices.end(), value) == choices.end()) {
      report(locate(node.source(), key_path), "key '" + key_path + "' = '" + shown(value) + "' is not one of " +
                                                  join_names(choices) + did_you_mean_suffix(value, choices));
      return std::nullopt;
    }
    return value;
  }

  bool check_length(const ParamSpec& spec, const toml::node& node, const std::string& key_path, std::size_t n) {
    if ((spec.min_length && n < *spec.min_length) || (spec.max_length && n > *spec.max_length)) {
      report(locate(node.source(), key_path),
             "key '" + key_path + "' must have " + format_length(spec) + ", got " + std::to_string(n));
      return false;
    }
    return true;
  }

  std::optional<ParamValue> convert(const ParamSpec& spec, const toml::node& node, const std::string& key_path) {
    switch (spec.type) {
      case ParamType::Bool: {
        if (const auto* b = node.as_boolean()) return ParamValue(b->get());
        type_error(node, key_path, "a boolean (true or false)");
        return std::nullopt;
      }
      case ParamType::Int: {
        const auto* i = node.as_integer();
        if (i == nullptr) {
          type_error(node, key_path, "an integer");
          return std::nullopt;
        }
        const std::int64_t value = i->get();
        if (!check_range(spec, node, key_path, static_cast<double>(value), std::to_string(value))) return std::nullopt;
        return ParamValue(value);
      }
      case ParamType::Double: {
        const auto x = number(spec, node, key_path);
        if (!x) return std::nullopt;
        return ParamValue(*x);
      }
      case ParamType::String: {
        auto s = string(spec, node, key_path);
        if (!s) return std::nullopt;
        return ParamValue(std::move(*s));
      }
      case ParamType::DoubleList:
      case ParamType::StringList: {
        const bool doubles = spec.type == ParamType::DoubleList;
        const auto* array = node.as_array();
        if (array == nullptr) {
          type_error(node, key_path, doubles ? "an array of numbers" : "an array of strings");
          return std::nullopt;
        }
        bool ok = check_length(spec, node, key_path, array->size());
        std::vector<double> xs;
        std::vector<std::string> ss;
        for (std::size_t k = 0; k < array->size(); ++k) {
          const std::string element_path = key_path + "[" + std::to_string(k) + "]";
          if (doubles) {
            const auto x = number(spec, (*array)[k], element_path);
            if (x) xs.push_back(*x);
            ok = ok && x.has_value();
          } else {
            auto s = string(spec, (*array)[k], element_path);
            if (s) ss.push_back(std::move(*s));
            ok = ok && s.has_value();
          }
        }
        if (!ok) return std::nullopt;
        if (doubles) return ParamValue(std::move(xs));
        return ParamValue(std::move(ss));
      }
      case ParamType::Table:
        break;
    }
    return std::nullopt;
  }

  std::string alternatives_kind(const ParamSpec& spec) const {
    return spec.alternatives->kind().empty() ? spec.name : spec.alternatives->kind();
  }

  void table_parameter(const ParamSpec& spec, const toml::node* node, const std::string& path,
                       detail::ParametersBuilder& builder) {
    const std::string key_path = join_path(path, spec.name);
    if (spec.is_array) {
      if (node == nullptr) {
        if (spec.required) report_missing("array of tables [[" + key_path + "]]" + parenthesis(spec));
        builder.add_table_array(spec.name, {}, file_, false);
        return;
      }
      const auto* array = node->as_array();
      if (array == nullptr) {
        type_error(*node, key_path, "an array of tables ([[" + key_path + "]])");
        return;
      }
      check_length(spec, *node, key_path, array->size());
      std::vector<Parameters> tables;
      for (std::size_t k = 0; k < array->size(); ++k) {
        const std::string element_path = key_path + "[" + std::to_string(k) + "]";
        const auto* element = (*array)[k].as_table();
        if (element == nullptr) {
          type_error((*array)[k], element_path, "a table");
          continue;
        }
        auto parameters = one_table(spec, element, element_path, locate(element->source(), element_path).text);
        if (parameters) tables.push_back(std::move(*parameters));
      }
      builder.add_table_array(spec.name, std::move(tables), locate(node->source(), key_path).text, true);
      return;
    }
    if (node == nullptr) {
      if (spec.required) {
        std::string what = spec.description;
        if (spec.alternatives) {
          what += std::string(what.empty() ? "" : "; ") + spec.selector_key + " = one of " +
                  join_names(spec.alternatives->names());
        }
        report_missing("section [" + key_path + "]" + (what.empty() ? "" : " (" + what + ")"));
        builder.add_section(spec.name, std::nullopt, file_, false);
      } else if (spec.fill_defaults) {
        builder.add_section(spec.name, one_table(spec, nullptr, key_path, file_), file_, false);
      } else {
        builder.add_section(spec.name, std::nullopt, file_, false);
      }
      return;
    }
    const auto* tbl = node->as_table();
    if (tbl == nullptr) {
      type_error(*node, key_path, "a table ([" + key_path + "])");
      return;
    }
    std::string where = locate(tbl->source(), key_path).text;
    builder.add_section(spec.name, one_table(spec, tbl, key_path, where), where, true);
  }

  // A section or one entry of a table array: its fixed schema, or the selected alternative.
  std::optional<Parameters> one_table(const ParamSpec& spec, const toml::table* tbl, const std::string& path,
                                      const std::string& where) {
    if (spec.section) return table(*spec.section, tbl, path, where, nullptr);
    const std::string selector_path = join_path(path, spec.selector_key);
    const toml::node* selector = tbl != nullptr ? tbl->get(spec.selector_key) : nullptr;
    std::string name;
    if (selector == nullptr) {
      if (!spec.default_selection) {
        report_missing("key '" + selector_path + "' (selects the " + alternatives_kind(spec) + ": one of " +
                       join_names(spec.alternatives->names()) + ")");
        return std::nullopt;
      }
      name = *spec.default_selection;
    } else if (const auto* s = selector->as_string()) {
      name = s->get();
    } else {
      type_error(*selector, selector_path, "a string (one of " + join_names(spec.alternatives->names()) + ")");
      return std::nullopt;
    }
    const Location location =
        selector != nullptr ? locate(selector->source(), selector_path) : Location{file_, 2, 0, 0};
    const Schema* alternative = nullptr;
    try {
      alternative = spec.alternatives->find(name);
    } catch (const InputError& e) {
      report(location, e.what());
      return std::nullopt;
    }
    if (alternative == nullptr) {
      report(location, unknown_name_message(alternatives_kind(spec), name, spec.alternatives->names()));
      return std::nullopt;
    }
    if (alternative->find(spec.selector_key) != nullptr)
      throw Error("schema: alternative '" + name + "' of [" + path + "] declares the selector key '" +
                  spec.selector_key + "' itself");
    const Selection selection{spec.selector_key, name, selector};
    return table(*alternative, tbl, path, where, &selection);
  }

  const SceneSource& scene_;
  std::string file_;
  std::vector<Issue> issues_;
};

// --- overrides ------------------------------------------------------------------------------

struct PathSegment {
  std::string name;
  std::optional<std::size_t> index;
};

std::string segment_path(const std::vector<PathSegment>& segments, std::size_t n) {
  std::string out;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) out += '.';
    out += segments[k].name;
    if (segments[k].index) {  // appended piecewise: GCC 12 -O3 warns (-Wrestrict) on "[" + s
      out += '[';
      out += std::to_string(*segments[k].index);
      out += ']';
    }
  }
  return out;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

}  // namespace

SceneSource::SceneSource(const SceneSource& other) : file(other.file), text(other.text), overrides(other.overrides) {
  // toml++ does not copy source locations: rebuild the table from the text when that gives
  // the same contents, otherwise (the table was edited directly) copy it without locations.
  try {
    SceneSource fresh = parse_scene_string(text, file.string());
    for (const auto& o : other.overrides) apply_override(fresh, o.assignment);
    if (fresh.table == other.table) {
      table = std::move(fresh.table);
      return;
    }
  } catch (const Error&) {
  }
  table = other.table;
}

SceneSource& SceneSource::operator=(const SceneSource& other) {
  if (this != &other) *this = SceneSource(other);
  return *this;
}

SceneSource parse_scene_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) throw InputError("scene file '" + file.string() + "': no such file");
  if (std::filesystem::is_directory(status))
    throw InputError("scene file '" + file.string() + "' is a directory, not a TOML file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("scene file '" + file.string() + "' cannot be read: " + std::strerror(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  return parse_scene_string(contents.str(), file.string());
}

SceneSource parse_scene_string(std::string_view text, std::string name) {
  SceneSource scene;
  scene.text = std::string(text);
  scene.table = parse_toml(scene.text, name);
  scene.file = std::move(name);
  return scene;
}

void apply_override(SceneSource& scene, std::string_view assignment) {
  const auto fail = [&](const std::string& why) { throw InputError("--set " + shown(assignment) + ": " + why); };
  const auto equals = assignment.find('=');
  if (equals == std::string_view::npos) fail("expected key.path=value");
  const std::string_view key = trim(assignment.substr(0, equals));
  const std::string_view text = trim(assignment.substr(equals + 1));
  if (key.empty()) fail("missing key before '='");
  if (text.empty()) fail("missing value after '=' (write key=\"\" for an empty string)");

  // key.path: segments of name or name[index], separated by dots.
  std::vector<PathSegment> segments;
  for (std::size_t begin = 0; begin <= key.size();) {
    std::size_t end = key.find('.', begin);
    if (end == std::string_view::npos) end = key.size();
    std::string_view segment = key.substr(begin, end - begin);
    PathSegment parsed;
    if (const auto bracket = segment.find('['); bracket != std::string_view::npos) {
      const std::string_view index = segment.substr(bracket + 1);
      if (index.size() < 2 || index.back() != ']' ||
          index.substr(0, index.size() - 1).find_first_not_of("0123456789") != std::string_view::npos)
        fail("invalid index in key '" + std::string(key) + "' (write name[0].key)");
      parsed.index = std::stoul(std::string(index.substr(0, index.size() - 1)));
      segment = segment.substr(0, bracket);
    }
    if (segment.empty() || segment.find_first_of(" \t\"'[]{}=#") != std::string_view::npos)
      fail("invalid key path '" + std::string(key) + "'");
    parsed.name = std::string(segment);
    segments.push_back(std::move(parsed));
    begin = end + 1;
  }

  // The value, as TOML if it parses; plain text otherwise.
  toml::table parsed;
  toml::node* value = nullptr;
  bool parsed_ok = false;
#if TOML_EXCEPTIONS
  try {
    parsed = toml::parse("v = " + std::string(text), std::string_view("--set"));
    parsed_ok = true;
  } catch (const toml::parse_error& e) {
    if (std::string_view("[{\"'").find(text.front()) != std::string_view::npos)
      fail("malformed value: " + std::string(e.description()));
  }
#else
  {
    toml::parse_result result = toml::parse("v = " + std::string(text), std::string_view("--set"));
    if (result) {
      parsed = std::move(result).table();
      parsed_ok = true;
    } else if (std::string_view("[{\"'").find(text.front()) != std::string_view::npos) {
      fail("malformed value: " + std::string(result.error().description()));
    }
  }
#endif
  if (parsed_ok) {
    if (parsed.size() != 1 || !parsed.contains("v")) fail("expected a single value");
    value = parsed.get("v");
  } else {
    parsed.insert_or_assign("v", std::string(text));
    value = parsed.get("v");
  }

  // Walk the tables down to the last segment, twice: first only checking (so that a failing
  // override leaves the scene as it was), then creating missing tables and setting the value.
  for (const bool apply : {false, true}) {
    toml::table* current = &scene.table;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const PathSegment& segment = segments[k];
      const bool last = k + 1 == segments.size();
      toml::node* child = current->get(segment.name);
      if (segment.index) {
        const std::string where = segment_path(segments, k) + (k ? "." : "") + segment.name;
        if (child == nullptr) fail("'" + where + "' is not in the scene (an index needs an existing array)");
        toml::array* array = child->as_array();
        if (array == nullptr) fail("'" + where + "' is " + with_article(node_type_name(*child)) + ", not an array");
        if (*segment.index >= array->size())
          fail("'" + where + "' has " + std::to_string(array->size()) + " entries; there is no [" +
               std::to_string(*segment.index) + "]");
        if (last) {
          if (apply) {
            const auto position = array->cbegin() + static_cast<std::ptrdiff_t>(*segment.index);
            value->visit([&](auto& v) { array->replace(position, std::move(v)); });
          }
          break;
        }
        current = (*array)[*segment.index].as_table();
        if (current == nullptr) fail("'" + segment_path(segments, k + 1) + "' is not a table");
        continue;
      }
      if (last) {
        if (apply) value->visit([&](auto& v) { current->insert_or_assign(segment.name, std::move(v)); });
        break;
      }
      if (child == nullptr) {
        if (!apply) {
          // Everything below is created; only an index could fail there.
          for (std::size_t j = k + 1; j < segments.size(); ++j)
            if (segments[j].index)
              fail("'" + segment_path(segments, j) + "." + segments[j].name +
                   "' is not in the scene (an index needs an existing array)");
          break;
        }
        current = current->insert(segment.name, toml::table{}).first->second.as_table();
      } else if (auto* t = child->as_table()) {
        current = t;
      } else {
        fail("'" + segment_path(segments, k + 1) + "' is " + with_article(node_type_name(*child)) + ", not a table");
      }
    }
  }
  scene.overrides.push_back({segment_path(segments, segments.size()), std::string(assignment)});
}

Parameters validate(const Schema& schema, const SceneSource& scene) {
  return Validator(scene).run(schema);
}

}  // namespace xefg
