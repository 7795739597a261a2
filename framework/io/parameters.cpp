#include "framework/io/parameters.hpp"

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

namespace {

std::string table_label(const std::string& path) {
  return path.empty() ? "the top-level table" : "[" + path + "]";
}

}  // namespace

const Parameters::Entry& Parameters::entry(std::string_view name, const char* accessor) const {
  for (const auto& e : entries_)
    if (e.name == name) return e;
  throw Error(std::string("Parameters::") + accessor + ": '" + std::string(name) + "' is not a parameter of " +
              table_label(path_) + " (its schema has: " + join_names(names()) + ")" +
              did_you_mean_suffix(name, names()));
}

template <class T>
const T& Parameters::value(std::string_view name, ParamType type, const char* accessor) const {
  const Entry& e = entry(name, accessor);
  if (e.type != type)
    throw Error(std::string("Parameters::") + accessor + ": '" + key_path(name) + "' is a " +
                std::string(to_string(e.type)) + ", not a " + std::string(to_string(type)));
  if (!e.value)
    throw Error(std::string("Parameters::") + accessor + ": optional '" + key_path(name) +
                "' was not given and has no default; check has() first");
  return std::get<T>(*e.value);
}

bool Parameters::get_bool(std::string_view name) const {
  return value<bool>(name, ParamType::Bool, "get_bool");
}
std::int64_t Parameters::get_int(std::string_view name) const {
  return value<std::int64_t>(name, ParamType::Int, "get_int");
}
double Parameters::get_double(std::string_view name) const {
  return value<double>(name, ParamType::Double, "get_double");
}
const std::string& Parameters::get_string(std::string_view name) const {
  return value<std::string>(name, ParamType::String, "get_string");
}
const std::vector<double>& Parameters::get_list(std::string_view name) const {
  return value<std::vector<double>>(name, ParamType::DoubleList, "get_list");
}
const std::vector<std::string>& Parameters::get_string_list(std::string_view name) const {
  return value<std::vector<std::string>>(name, ParamType::StringList, "get_string_list");
}

bool Parameters::has(std::string_view name) const {
  return entry(name, "has").present;
}
bool Parameters::given(std::string_view name) const {
  return entry(name, "given").given;
}

const Parameters& Parameters::section(std::string_view name) const {
  const Entry& e = entry(name, "section");
  if (e.type != ParamType::Table || e.is_array)
    throw Error("Parameters::section: '" + key_path(name) + "' is not a section" +
                (e.is_array ? " (it is an array of tables: use table_array)" : ""));
  if (e.tables.empty())
    throw Error("Parameters::section: optional section [" + key_path(name) + "] was not given; check has() first");
  return e.tables.front();
}

const std::vector<Parameters>& Parameters::table_array(std::string_view name) const {
  const Entry& e = entry(name, "table_array");
  if (e.type != ParamType::Table || !e.is_array)
    throw Error("Parameters::table_array: '" + key_path(name) + "' is not an array of tables");
  return e.tables;
}

std::string Parameters::where(std::string_view name) const {
  return entry(name, "where").where;
}

std::string Parameters::key_path(std::string_view name) const {
  return path_.empty() ? std::string(name) : path_ + "." + std::string(name);
}

void Parameters::fail(std::string_view name, std::string_view message) const {
  throw InputError(where(name) + ": key '" + key_path(name) + "' " + std::string(message));
}

void Parameters::fail_int_range(std::string_view name, std::int64_t v, std::intmax_t lo, std::uintmax_t hi) const {
  fail(name, "= " + std::to_string(v) + " is outside the range this program holds it in, [" + std::to_string(lo) +
                 ", " + std::to_string(hi) + "]");
}

std::vector<std::string> Parameters::names() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

nlohmann::json Parameters::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& e : entries_) {
    if (!e.present) continue;
    if (e.type != ParamType::Table) {
      out[e.name] = std::visit([](const auto& v) { return nlohmann::json(v); }, *e.value);
    } else if (e.is_array) {
      nlohmann::json array = nlohmann::json::array();
      for (const auto& table : e.tables) array.push_back(table.to_json());
      out[e.name] = std::move(array);
    } else {
      out[e.name] = e.tables.front().to_json();
    }
  }
  return out;
}

namespace detail {

ParametersBuilder::ParametersBuilder(std::string path, std::string where) {
  parameters_.path_ = std::move(path);
  parameters_.where_ = std::move(where);
}

void ParametersBuilder::add_value(std::string name, ParamType type, std::optional<ParamValue> value, std::string where,
                                  bool given) {
  Parameters::Entry e;
  e.name = std::move(name);
  e.type = type;
  e.present = value.has_value();
  e.value = std::move(value);
  e.where = std::move(where);
  e.given = given;
  parameters_.entries_.push_back(std::move(e));
}

void ParametersBuilder::add_section(std::string name, std::optional<Parameters> table, std::string where, bool given) {
  Parameters::Entry e;
  e.name = std::move(name);
  e.type = ParamType::Table;
  e.present = table.has_value();
  if (table) e.tables.push_back(std::move(*table));
  e.where = std::move(where);
  e.given = given;
  parameters_.entries_.push_back(std::move(e));
}

void ParametersBuilder::add_table_array(std::string name, std::vector<Parameters> tables, std::string where,
                                        bool given) {
  Parameters::Entry e;
  e.name = std::move(name);
  e.type = ParamType::Table;
  e.is_array = true;
  e.present = given;
  e.tables = std::move(tables);
  e.where = std::move(where);
  e.given = given;
  parameters_.entries_.push_back(std::move(e));
}

}  // namespace detail

}  // namespace xefg
