// The validated values of one scene table (built by validate() in scene.hpp): every key of the
// schema is present, given or defaulted, with its source location for later messages.
// Invariants: values have the schema's types (an int key holds std::int64_t); asking for a name
// the schema does not declare, or with the wrong type, is a programming error (xefg::Error).
#pragma once

#include <concepts>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "framework/io/schema.hpp"

namespace xefg {

namespace detail {
class ParametersBuilder;
}

class Parameters {
 public:
  Parameters() = default;  // an empty table, as for a schema without keys

  bool get_bool(std::string_view name) const;
  std::int64_t get_int(std::string_view name) const;
  /// An int key held in a narrower integer type T (an int count of steps or cells): InputError
  /// naming the key's file:line and T's range when the value does not fit, never a truncation.
  template <std::integral T>
  T get_int_as(std::string_view name) const {
    const std::int64_t v = get_int(name);
    if (!int_fits(v, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()))
      fail_int_range(name, v, std::numeric_limits<T>::min(), std::numeric_limits<T>::max());
    return static_cast<T>(v);
  }
  double get_double(std::string_view name) const;
  const std::string& get_string(std::string_view name) const;
  const std::vector<double>& get_list(std::string_view name) const;
  const std::vector<std::string>& get_string_list(std::string_view name) const;

  /// The key was given in the scene (or by --set) or has a default; sections: present.
  bool has(std::string_view name) const;
  /// The key was given in the scene or by --set (not defaulted).
  bool given(std::string_view name) const;

  /// A [name] section (plain or selected); Error if it is optional and absent.
  const Parameters& section(std::string_view name) const;
  /// The tables of [[name]]; empty when absent.
  const std::vector<Parameters>& table_array(std::string_view name) const;

  /// For a table validated by a selector: the alternative's name ("fem-q4"); "" otherwise.
  const std::string& selected() const { return selected_; }

  /// "scene.toml:12:5" for a given key, "--set method.dilation=3" for an override, the file
  /// name alone for a defaulted key.
  std::string where(std::string_view name) const;
  /// Where this table is (its [header], or the file name for a defaulted section).
  const std::string& where() const { return where_; }
  /// The dotted path of this table: "" at top level, "method", "bc[0]".
  const std::string& path() const { return path_; }
  /// The dotted path of one of its keys: "method.dilation".
  std::string key_path(std::string_view name) const;

  /// Throws InputError "<where(name)>: key '<key_path(name)>' <message>", for checks a schema
  /// cannot express (a dilation too small for the basis order, inconsistent keys).
  [[noreturn]] void fail(std::string_view name, std::string_view message) const;

  /// The keys in schema order.
  std::vector<std::string> names() const;

  /// Every present value (given or defaulted), sections as objects, arrays as arrays: the
  /// echo of the inputs for summary.json.
  nlohmann::json to_json() const;

 private:
  friend class detail::ParametersBuilder;

  struct Entry {
    std::string name;
    ParamType type = ParamType::Double;
    std::optional<ParamValue> value;  // scalars and lists; empty if optional and absent
    std::string where;
    bool given = false;
    bool present = false;
    bool is_array = false;
    std::vector<Parameters> tables;  // sections: one (if present); table arrays: each table
  };

  const Entry& entry(std::string_view name, const char* accessor) const;
  static bool int_fits(std::int64_t v, std::intmax_t lo, std::uintmax_t hi) {
    return v >= lo && (v < 0 || static_cast<std::uintmax_t>(v) <= hi);
  }
  [[noreturn]] void fail_int_range(std::string_view name, std::int64_t v, std::intmax_t lo, std::uintmax_t hi) const;
  template <class T>
  const T& value(std::string_view name, ParamType type, const char* accessor) const;

  std::string path_;
  std::string where_;
  std::string selected_;
  std::vector<Entry> entries_;
};

namespace detail {

/// Assembles a Parameters; used by scene validation.
class ParametersBuilder {
 public:
  ParametersBuilder(std::string path, std::string where);
  void set_selected(std::string name) { parameters_.selected_ = std::move(name); }
  void add_value(std::string name, ParamType type, std::optional<ParamValue> value, std::string where, bool given);
  void add_section(std::string name, std::optional<Parameters> table, std::string where, bool given);
  void add_table_array(std::string name, std::vector<Parameters> tables, std::string where, bool given);
  Parameters build() && { return std::move(parameters_); }

 private:
  Parameters parameters_;
};

}  // namespace detail

}  // namespace xefg
