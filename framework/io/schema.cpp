#include "framework/io/schema.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

namespace {

std::string format_bound(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

bool is_numeric(ParamType type) {
  return type == ParamType::Int || type == ParamType::Double || type == ParamType::DoubleList;
}

bool is_list(ParamType type) {
  return type == ParamType::DoubleList || type == ParamType::StringList;
}

nlohmann::json value_to_json(const ParamValue& value) {
  return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

}  // namespace

std::vector<std::string> allowed_choices(const ParamSpec& spec) {
  return spec.choices_from ? spec.choices_from() : spec.choices;
}

namespace {

bool in_choices(const ParamSpec& spec, const std::string& s) {
  const auto choices = allowed_choices(spec);
  if (choices.empty()) return true;
  for (const auto& c : choices)
    if (c == s) return true;
  return false;
}

std::string pad(int indent) {
  return std::string(static_cast<std::size_t>(std::max(indent, 0)), ' ');
}

}  // namespace

std::string_view to_string(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::String:
      return "string";
    case ParamType::DoubleList:
      return "list of double";
    case ParamType::StringList:
      return "list of string";
    case ParamType::Table:
      return "table";
  }
  return "unknown";
}

std::string format_value(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double x) const { return format_bound(x); }
    std::string operator()(const std::string& s) const { return "'" + s + "'"; }
    std::string operator()(const std::vector<double>& list) const {
      std::string out = "[";
      for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", " : "") + format_bound(list[i]);
      return out + "]";
    }
    std::string operator()(const std::vector<std::string>& list) const {
      std::string out = "[";
      for (std::size_t i = 0; i < list.size(); ++i) out += (i ? ", '" : "'") + list[i] + "'";
      return out + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

std::string format_range(const ParamSpec& spec) {
  return std::string(spec.min_exclusive || !spec.min ? "(" : "[") + (spec.min ? format_bound(*spec.min) : "-inf") +
         ", " + (spec.max ? format_bound(*spec.max) : "inf") + (spec.max_exclusive || !spec.max ? ")" : "]");
}

bool in_range(const ParamSpec& spec, double x) {
  if (std::isnan(x)) return false;
  if (spec.min && (spec.min_exclusive ? !(x > *spec.min) : !(x >= *spec.min))) return false;
  if (spec.max && (spec.max_exclusive ? !(x < *spec.max) : !(x <= *spec.max))) return false;
  return true;
}

std::string format_length(const ParamSpec& spec) {
  const auto& lo = spec.min_length;
  const auto& hi = spec.max_length;
  if (lo && hi && *lo == *hi) return std::to_string(*lo) + (*lo == 1 ? " entry" : " entries");
  if (lo && hi) return std::to_string(*lo) + " to " + std::to_string(*hi) + " entries";
  if (lo) return "at least " + std::to_string(*lo) + (*lo == 1 ? " entry" : " entries");
  if (hi) return "at most " + std::to_string(*hi) + (*hi == 1 ? " entry" : " entries");
  return {};
}

// --- ParamBuilder ---------------------------------------------------------------------------

const ParamSpec& ParamBuilder::spec() const {
  return schema_->params_[index_];
}
ParamSpec& ParamBuilder::mutable_spec() {
  return schema_->params_[index_];
}

ParamBuilder& ParamBuilder::set_bounds(std::optional<double> lo, bool lo_exclusive, std::optional<double> hi,
                                       bool hi_exclusive) {
  ParamSpec& s = mutable_spec();
  if (!is_numeric(s.type))
    throw Error("schema: a range on " + std::string(to_string(s.type)) + " parameter '" + s.name +
                "' (only int, double and list of double have ranges)");
  if (lo && hi && !(*lo <= *hi)) throw Error("schema: empty range for parameter '" + s.name + "'");
  s.min = lo;
  s.min_exclusive = lo_exclusive;
  s.max = hi;
  s.max_exclusive = hi_exclusive;
  check_default();
  return *this;
}

ParamBuilder& ParamBuilder::range(double lo, double hi) {
  return set_bounds(lo, false, hi, false);
}
ParamBuilder& ParamBuilder::range_exclusive_max(double lo, double hi) {
  return set_bounds(lo, false, hi, true);
}
ParamBuilder& ParamBuilder::range_exclusive_min(double lo, double hi) {
  return set_bounds(lo, true, hi, false);
}
ParamBuilder& ParamBuilder::range_exclusive(double lo, double hi) {
  return set_bounds(lo, true, hi, true);
}
ParamBuilder& ParamBuilder::at_least(double lo) {
  return set_bounds(lo, false, spec().max, spec().max_exclusive);
}
ParamBuilder& ParamBuilder::greater_than(double lo) {
  return set_bounds(lo, true, spec().max, spec().max_exclusive);
}
ParamBuilder& ParamBuilder::at_most(double hi) {
  return set_bounds(spec().min, spec().min_exclusive, hi, false);
}
ParamBuilder& ParamBuilder::less_than(double hi) {
  return set_bounds(spec().min, spec().min_exclusive, hi, true);
}

ParamBuilder& ParamBuilder::choices_from(std::function<std::vector<std::string>()> allowed) {
  ParamSpec& s = mutable_spec();
  if (s.type != ParamType::String && s.type != ParamType::StringList)
    throw Error("schema: choices on " + std::string(to_string(s.type)) + " parameter '" + s.name + "'");
  s.choices_from = std::move(allowed);
  return *this;
}

ParamBuilder& ParamBuilder::choices(std::vector<std::string> allowed) {
  ParamSpec& s = mutable_spec();
  if (s.type != ParamType::String && s.type != ParamType::StringList)
    throw Error("schema: choices on " + std::string(to_string(s.type)) + " parameter '" + s.name + "'");
  if (allowed.empty()) throw Error("schema: empty choices for parameter '" + s.name + "'");
  s.choices = std::move(allowed);
  check_default();
  return *this;
}

ParamBuilder& ParamBuilder::length(std::size_t n) {
  return length_range(n, n);
}

ParamBuilder& ParamBuilder::length_range(std::size_t lo, std::size_t hi) {
  ParamSpec& s = mutable_spec();
  if (!is_list(s.type) && !(s.type == ParamType::Table && s.is_array))
    throw Error("schema: a length on " + std::string(to_string(s.type)) + " parameter '" + s.name + "'");
  if (lo > hi) throw Error("schema: empty length range for parameter '" + s.name + "'");
  s.min_length = lo;
  s.max_length = hi;
  check_default();
  return *this;
}

ParamBuilder& ParamBuilder::min_length(std::size_t lo) {
  ParamSpec& s = mutable_spec();
  if (!is_list(s.type) && !(s.type == ParamType::Table && s.is_array))
    throw Error("schema: a length on " + std::string(to_string(s.type)) + " parameter '" + s.name + "'");
  s.min_length = lo;
  s.max_length.reset();
  check_default();
  return *this;
}

ParamBuilder& ParamBuilder::continuable() {
  mutable_spec().continuable = true;
  return *this;
}

bool Schema::is_continuable(std::string_view key_path) const {
  const auto dot = key_path.find('.');
  std::string_view name = key_path.substr(0, dot);
  name = name.substr(0, name.find('['));  // "block[0]" -> "block"
  const ParamSpec* spec = find(name);
  if (spec == nullptr) return false;
  if (spec->continuable) return true;
  if (dot == std::string_view::npos || spec->type != ParamType::Table) return false;
  const std::string_view rest = key_path.substr(dot + 1);
  if (spec->section) return spec->section->is_continuable(rest);
  if (!spec->alternatives) return false;
  for (const auto& alternative : spec->alternatives->names())
    if (const Schema* schema = spec->alternatives->find(alternative); schema && schema->is_continuable(rest))
      return true;
  return false;
}

ParamBuilder& ParamBuilder::expression() {
  ParamSpec& s = mutable_spec();
  if (s.type != ParamType::String && s.type != ParamType::StringList)
    throw Error("schema: expression on " + std::string(to_string(s.type)) + " parameter '" + s.name + "'");
  s.expression = true;
  return *this;
}

ParamBuilder& ParamBuilder::optional() {
  ParamSpec& s = mutable_spec();
  s.required = false;
  s.default_value.reset();
  s.fill_defaults = false;  // a default selection, if any, still serves a present section
  return *this;
}

ParamBuilder& ParamBuilder::required() {
  ParamSpec& s = mutable_spec();
  s.required = true;
  s.default_value.reset();
  s.fill_defaults = false;
  return *this;
}

ParamBuilder& ParamBuilder::default_selection(std::string name) {
  ParamSpec& s = mutable_spec();
  if (s.selector_key.empty())
    throw Error("schema: default_selection on parameter '" + s.name + "', which is not a selector");
  s.default_selection = std::move(name);
  s.required = false;
  s.fill_defaults = !s.is_array;
  return *this;
}

void ParamBuilder::check_default() const {
  const ParamSpec& s = spec();
  if (!s.default_value) return;
  const auto bad = [&](const std::string& why) {
    throw Error("schema: default " + format_value(*s.default_value) + " of parameter '" + s.name + "' " + why);
  };
  const auto check_number = [&](double x) {
    if (!in_range(s, x)) bad("is out of its range " + format_range(s));
  };
  const auto check_length = [&](std::size_t n) {
    if ((s.min_length && n < *s.min_length) || (s.max_length && n > *s.max_length))
      bad("does not have " + format_length(s));
  };
  const ParamValue& v = *s.default_value;
  if (const auto* i = std::get_if<std::int64_t>(&v)) check_number(static_cast<double>(*i));
  if (const auto* x = std::get_if<double>(&v)) check_number(*x);
  if (const auto* str = std::get_if<std::string>(&v)) {
    if (!in_choices(s, *str)) bad("is not one of " + join_names(allowed_choices(s)));
  }
  if (const auto* list = std::get_if<std::vector<double>>(&v)) {
    for (double x : *list) check_number(x);
    check_length(list->size());
  }
  if (const auto* list = std::get_if<std::vector<std::string>>(&v)) {
    for (const auto& str : *list)
      if (!in_choices(s, str)) bad("is not one of " + join_names(allowed_choices(s)));
    check_length(list->size());
  }
}

// --- Schema ---------------------------------------------------------------------------------

ParamBuilder Schema::add(ParamSpec spec) {
  if (spec.name.empty()) throw Error("schema: a parameter without a name");
  for (const char c : spec.name)
    if (c == '.' || c == '[' || c == ']' || c == '=' || c == ' ' || c == '"')
      throw Error("schema: parameter name '" + spec.name + "' contains '" + std::string(1, c) + "'");
  if (find(spec.name) != nullptr) throw Error("schema: parameter '" + spec.name + "' declared twice");
  if (spec.type == ParamType::Table) {
    const bool selector = !spec.selector_key.empty();
    if (selector != (spec.alternatives != nullptr) || selector == (spec.section != nullptr))
      throw Error("schema: table parameter '" + spec.name +
                  "' needs either a schema or a selector key with alternatives");
  } else if (spec.section || spec.alternatives || spec.is_array || !spec.selector_key.empty()) {
    throw Error("schema: parameter '" + spec.name + "' is not a table but has table fields");
  }
  if (spec.required && spec.default_value)
    throw Error("schema: parameter '" + spec.name + "' is required and has a default");
  params_.push_back(std::move(spec));
  ParamBuilder builder(*this, params_.size() - 1);
  builder.check_default();
  return builder;
}

ParamBuilder Schema::add_value(std::string name, ParamType type, std::optional<ParamValue> default_value, bool required,
                               std::string description, std::string units) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.units = std::move(units);
  spec.type = type;
  spec.default_value = std::move(default_value);
  spec.required = required;
  return add(std::move(spec));
}

ParamBuilder Schema::add_bool(std::string name, bool default_value, std::string description) {
  return add_value(std::move(name), ParamType::Bool, default_value, false, std::move(description), "");
}
ParamBuilder Schema::add_int(std::string name, std::int64_t default_value, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::Int, default_value, false, std::move(description), std::move(units));
}
ParamBuilder Schema::add_double(std::string name, double default_value, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::Double, default_value, false, std::move(description), std::move(units));
}
ParamBuilder Schema::add_string(std::string name, std::string default_value, std::string description) {
  return add_value(std::move(name), ParamType::String, std::move(default_value), false, std::move(description), "");
}
ParamBuilder Schema::add_list(std::string name, std::vector<double> default_value, std::string description,
                              std::string units) {
  return add_value(std::move(name), ParamType::DoubleList, std::move(default_value), false, std::move(description),
                   std::move(units));
}
ParamBuilder Schema::add_string_list(std::string name, std::vector<std::string> default_value,
                                     std::string description) {
  return add_value(std::move(name), ParamType::StringList, std::move(default_value), false, std::move(description), "");
}

ParamBuilder Schema::required_bool(std::string name, std::string description) {
  return add_value(std::move(name), ParamType::Bool, std::nullopt, true, std::move(description), "");
}
ParamBuilder Schema::required_int(std::string name, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::Int, std::nullopt, true, std::move(description), std::move(units));
}
ParamBuilder Schema::required_double(std::string name, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::Double, std::nullopt, true, std::move(description), std::move(units));
}
ParamBuilder Schema::required_string(std::string name, std::string description) {
  return add_value(std::move(name), ParamType::String, std::nullopt, true, std::move(description), "");
}
ParamBuilder Schema::required_list(std::string name, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::DoubleList, std::nullopt, true, std::move(description),
                   std::move(units));
}
ParamBuilder Schema::required_string_list(std::string name, std::string description) {
  return add_value(std::move(name), ParamType::StringList, std::nullopt, true, std::move(description), "");
}

ParamBuilder Schema::optional_bool(std::string name, std::string description) {
  return add_value(std::move(name), ParamType::Bool, std::nullopt, false, std::move(description), "");
}
ParamBuilder Schema::optional_int(std::string name, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::Int, std::nullopt, false, std::move(description), std::move(units));
}
ParamBuilder Schema::optional_double(std::string name, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::Double, std::nullopt, false, std::move(description), std::move(units));
}
ParamBuilder Schema::optional_string(std::string name, std::string description) {
  return add_value(std::move(name), ParamType::String, std::nullopt, false, std::move(description), "");
}
ParamBuilder Schema::optional_list(std::string name, std::string description, std::string units) {
  return add_value(std::move(name), ParamType::DoubleList, std::nullopt, false, std::move(description),
                   std::move(units));
}
ParamBuilder Schema::optional_string_list(std::string name, std::string description) {
  return add_value(std::move(name), ParamType::StringList, std::nullopt, false, std::move(description), "");
}

ParamBuilder Schema::add_section(std::string name, Schema schema, std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.type = ParamType::Table;
  spec.fill_defaults = true;
  spec.section = std::make_shared<const Schema>(std::move(schema));
  return add(std::move(spec));
}

ParamBuilder Schema::add_selector_section(std::string name, std::string selector_key, SchemaAlternatives alternatives,
                                          std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.type = ParamType::Table;
  spec.required = true;
  spec.selector_key = std::move(selector_key);
  spec.alternatives = std::make_shared<const SchemaAlternatives>(std::move(alternatives));
  return add(std::move(spec));
}

ParamBuilder Schema::add_table_array(std::string name, Schema schema, std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.type = ParamType::Table;
  spec.is_array = true;
  spec.section = std::make_shared<const Schema>(std::move(schema));
  return add(std::move(spec));
}

ParamBuilder Schema::add_selector_table_array(std::string name, std::string selector_key,
                                              SchemaAlternatives alternatives, std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.description = std::move(description);
  spec.type = ParamType::Table;
  spec.is_array = true;
  spec.selector_key = std::move(selector_key);
  spec.alternatives = std::make_shared<const SchemaAlternatives>(std::move(alternatives));
  return add(std::move(spec));
}

void Schema::extend(const Schema& other) {
  for (const auto& spec : other.params_) add(spec);
}

const ParamSpec* Schema::find(std::string_view name) const {
  for (const auto& spec : params_)
    if (spec.name == name) return &spec;
  return nullptr;
}

std::vector<std::string> Schema::names() const {
  std::vector<std::string> out;
  out.reserve(params_.size());
  for (const auto& spec : params_) out.push_back(spec.name);
  return out;
}

std::string Schema::describe(int indent) const {
  std::ostringstream out;
  const std::string p = pad(indent);
  for (const auto& s : params_) {
    if (s.type != ParamType::Table) {
      out << p << s.name << " (" << to_string(s.type);
      if (s.default_value)
        out << ", default " << format_value(*s.default_value);
      else
        out << (s.required ? ", required" : ", optional");
      if (s.min || s.max) out << ", range " << format_range(s);
      if (const auto c = allowed_choices(s); !c.empty()) out << ", one of " << join_names(c);
      if (s.expression) out << ", number or expression of x, y, z";
      if (s.min_length || s.max_length) out << ", " << format_length(s);
      if (!s.units.empty()) out << ", units " << s.units;
      out << "): " << s.description << '\n';
      continue;
    }
    const std::string header = s.is_array ? "[[" + s.name + "]]" : "[" + s.name + "]";
    out << p << header << " (";
    if (s.is_array)
      out << "array of tables" << (s.required ? ", required" : ", optional");
    else if (s.required)
      out << "required section";
    else if (s.fill_defaults)
      out << "section";
    else
      out << "optional section";
    if (s.min_length || s.max_length) out << ", " << format_length(s);
    if (s.alternatives) {
      out << ", selected by " << s.selector_key << " = " << join_names(s.alternatives->names(), " | ");
      if (s.default_selection) out << ", default '" << *s.default_selection << "'";
    }
    out << "): " << s.description << '\n';
    if (s.section) out << s.section->describe(indent + 2);
    if (s.alternatives) {
      for (const auto& name : s.alternatives->names()) {
        const Schema* alternative = s.alternatives->find(name);
        out << p << "  " << s.selector_key << " = \"" << name << "\"";
        if (alternative != nullptr && !alternative->description().empty()) out << ": " << alternative->description();
        out << '\n';
        if (alternative != nullptr) out << alternative->describe(indent + 4);
      }
    }
  }
  return out.str();
}

nlohmann::json Schema::to_json() const {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& s : params_) {
    nlohmann::json j;
    j["name"] = s.name;
    j["description"] = s.description;
    j["required"] = s.required;
    if (s.type != ParamType::Table) {
      j["type"] = std::string(to_string(s.type));
      if (!s.units.empty()) j["units"] = s.units;
      if (s.default_value) j["default"] = value_to_json(*s.default_value);
      if (s.min) {
        j["min"] = *s.min;
        j["min_exclusive"] = s.min_exclusive;
      }
      if (s.max) {
        j["max"] = *s.max;
        j["max_exclusive"] = s.max_exclusive;
      }
      if (const auto c = allowed_choices(s); !c.empty()) j["choices"] = c;
    } else {
      j["type"] = s.is_array ? "table_array" : "table";
      if (!s.is_array) j["defaulted"] = s.fill_defaults;
      if (s.section) j["schema"] = s.section->to_json();
      if (s.alternatives) {
        j["selector_key"] = s.selector_key;
        if (s.default_selection) j["default_selection"] = *s.default_selection;
        nlohmann::json alternatives = nlohmann::json::object();
        for (const auto& name : s.alternatives->names()) {
          const Schema* alternative = s.alternatives->find(name);
          alternatives[name] = alternative != nullptr ? alternative->to_json() : nlohmann::json();
        }
        j["alternatives"] = std::move(alternatives);
      }
    }
    if (s.min_length) j["min_length"] = *s.min_length;
    if (s.max_length) j["max_length"] = *s.max_length;
    params.push_back(std::move(j));
  }
  nlohmann::json out;
  out["description"] = description_;
  out["parameters"] = std::move(params);
  return out;
}

// --- SchemaAlternatives ---------------------------------------------------------------------

SchemaAlternatives::SchemaAlternatives(std::map<std::string, Schema> alternatives) {
  auto shared = std::make_shared<const std::map<std::string, Schema>>(std::move(alternatives));
  names_ = [shared] {
    std::vector<std::string> names;
    for (const auto& [name, schema] : *shared) names.push_back(name);
    return names;
  };
  find_ = [shared](std::string_view name) -> const Schema* {
    const auto it = shared->find(std::string(name));
    return it == shared->end() ? nullptr : &it->second;
  };
}

SchemaAlternatives::SchemaAlternatives(std::initializer_list<std::pair<const std::string, Schema>> alternatives)
    : SchemaAlternatives(std::map<std::string, Schema>(alternatives)) {}

SchemaAlternatives::SchemaAlternatives(std::string kind, NamesFunction names, FindFunction find)
    : kind_(std::move(kind)), names_(std::move(names)), find_(std::move(find)) {
  if (!names_ || !find_) throw Error("SchemaAlternatives: empty callback");
}

SchemaAlternatives with_shared_keys(const SchemaAlternatives& entries, Schema shared) {
  struct Composed {
    SchemaAlternatives entries;
    Schema shared;
    std::map<std::string, std::unique_ptr<Schema>, std::less<>> schemas;
  };
  auto state = std::make_shared<Composed>(Composed{entries, std::move(shared), {}});
  return SchemaAlternatives(
      entries.kind(), [state] { return state->entries.names(); },
      [state](std::string_view name) -> const Schema* {
        const Schema* own = state->entries.find(name);
        if (own == nullptr) return nullptr;
        if (const auto it = state->schemas.find(name); it != state->schemas.end()) return it->second.get();
        auto schema = std::make_unique<Schema>(own->description());
        schema->extend(state->shared);
        schema->extend(*own);
        return state->schemas.emplace(std::string(name), std::move(schema)).first->second.get();
      });
}

}  // namespace xefg
