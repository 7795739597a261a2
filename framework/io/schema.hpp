// A component's parameter schema (MOOSE's validParams): the keys of one TOML table with their
// types, defaults, ranges, choices, units and descriptions, plus nested sections, selected
// sections (`type = "fem-q4"` picks the sub-schema) and arrays of tables ([[bc]]). It is the one
// source for scene validation (scene.hpp) and for `xefg describe`.
// Invariants: names are unique within a schema; every default satisfies its own constraints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace xefg {

/// StringList is an addition to the scalar types, for keys like `plugins = ["a.so"]`.
enum class ParamType { Bool, Int, Double, String, DoubleList, StringList, Table };

/// "bool", "int", "double", "string", "list of double", "list of string", "table".
std::string_view to_string(ParamType type);

/// A parameter value; the alternative held matches the ParamType (Int holds std::int64_t).
using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;

/// A value as written in messages and describe(): 2, 0.25, 'plane_stress', [0, 1].
std::string format_value(const ParamValue& value);

class Schema;
class SchemaAlternatives;

/// One key of a schema. Scalars and lists use the value fields; Table parameters (sections and
/// arrays of tables) use the table fields. min/max apply to numbers and to list elements,
/// choices to strings and string-list elements, min_length/max_length to lists and table arrays.
struct ParamSpec {
  std::string name;
  std::string description;
  std::string units;  // "" when not a physical quantity; "1" for dimensionless ratios
  ParamType type = ParamType::Double;
  std::optional<ParamValue> default_value;
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;
  std::function<std::vector<std::string>()> choices_from;  // choices read at validation time
  bool expression = false;  // String/StringList holding expressions: a number is accepted too
  bool required = false;    // absent → error (otherwise absent → default, or not present)
  std::optional<std::size_t> min_length;
  std::optional<std::size_t> max_length;
  bool continuable = false;  // `xefg run --restart` may change it (an end time, output intervals)

  // type == Table only.
  bool is_array = false;                  // [[name]]: a list of tables, each validated alike
  bool fill_defaults = false;             // an absent section is validated as an empty table
  std::shared_ptr<const Schema> section;  // the fixed schema of the table(s), or null with:
  std::string selector_key;               // the table's key whose value names one of the alternatives
  std::shared_ptr<const SchemaAlternatives> alternatives;
  std::optional<std::string> default_selection;  // used when the selector key is absent
};

/// The allowed strings of a String/StringList parameter (choices, or choices_from() now);
/// empty: any string.
std::vector<std::string> allowed_choices(const ParamSpec& spec);

/// The declared bounds as an interval, "[0, 0.5)", "(0, inf)".
std::string format_range(const ParamSpec& spec);
/// Whether x satisfies the declared bounds (NaN never does).
bool in_range(const ParamSpec& spec, double x);
/// The declared length, "2 entries", "at least 1 entry"; "" when unconstrained.
std::string format_length(const ParamSpec& spec);

/// Refines the ParamSpec just added: `s.add_double(...).range(1.0, 6.0)`. Each call checks that
/// the default still satisfies the constraints (a schema bug throws xefg::Error at once).
class ParamBuilder {
 public:
  ParamBuilder& range(double lo, double hi);                // [lo, hi]
  ParamBuilder& range_exclusive_max(double lo, double hi);  // [lo, hi)
  ParamBuilder& range_exclusive_min(double lo, double hi);  // (lo, hi]
  ParamBuilder& range_exclusive(double lo, double hi);      // (lo, hi)
  ParamBuilder& at_least(double lo);                        // [lo, inf)
  ParamBuilder& greater_than(double lo);                    // (lo, inf)
  ParamBuilder& at_most(double hi);                         // (-inf, hi]
  ParamBuilder& less_than(double hi);                       // (-inf, hi)
  ParamBuilder& positive() { return greater_than(0.0); }
  ParamBuilder& non_negative() { return at_least(0.0); }
  ParamBuilder& choices(std::vector<std::string> allowed);
  /// Choices read when a scene is validated or described (a registry's names, so entries a
  /// plugin adds later are allowed). The default must be among them then.
  ParamBuilder& choices_from(std::function<std::vector<std::string>()> allowed);
  /// String or string-list keys that hold expressions (io/expression.hpp): a TOML number is
  /// accepted as well and kept in its shortest exact decimal form.
  ParamBuilder& expression();
  ParamBuilder& length(std::size_t n);  // lists: exactly n elements; table arrays: n tables
  ParamBuilder& length_range(std::size_t lo, std::size_t hi);
  ParamBuilder& min_length(std::size_t lo);
  /// Absent → not present (has() is false): no default, no defaulted section.
  ParamBuilder& optional();
  /// Absent → error.
  ParamBuilder& required();
  /// A key (or a whole section) that `xefg run --restart DIR` may change: the end time, step
  /// limits, output and checkpoint intervals; every other input is fixed by the checkpoint.
  ParamBuilder& continuable();
  /// Selector sections: the alternative used when the selector key (or the section) is absent.
  ParamBuilder& default_selection(std::string name);

  const ParamSpec& spec() const;

 private:
  friend class Schema;
  ParamBuilder(Schema& schema, std::size_t index) : schema_(&schema), index_(index) {}
  ParamSpec& mutable_spec();
  ParamBuilder& set_bounds(std::optional<double> lo, bool lo_exclusive, std::optional<double> hi, bool hi_exclusive);
  void check_default() const;

  Schema* schema_;
  std::size_t index_;
};

/// The parameters of one table, in declaration order (which describe() and messages keep).
class Schema {
 public:
  Schema() = default;
  explicit Schema(std::string description) : description_(std::move(description)) {}

  const std::string& description() const { return description_; }
  void set_description(std::string description) { description_ = std::move(description); }

  // Keys with a default.
  ParamBuilder add_bool(std::string name, bool default_value, std::string description);
  ParamBuilder add_int(std::string name, std::int64_t default_value, std::string description, std::string units = "");
  ParamBuilder add_double(std::string name, double default_value, std::string description, std::string units = "");
  ParamBuilder add_string(std::string name, std::string default_value, std::string description);
  ParamBuilder add_list(std::string name, std::vector<double> default_value, std::string description,
                        std::string units = "");
  ParamBuilder add_string_list(std::string name, std::vector<std::string> default_value, std::string description);

  // Keys the scene must give.
  ParamBuilder required_bool(std::string name, std::string description);
  ParamBuilder required_int(std::string name, std::string description, std::string units = "");
  ParamBuilder required_double(std::string name, std::string description, std::string units = "");
  ParamBuilder required_string(std::string name, std::string description);
  ParamBuilder required_list(std::string name, std::string description, std::string units = "");
  ParamBuilder required_string_list(std::string name, std::string description);

  // Keys that may be absent, without a default (check Parameters::has before reading).
  ParamBuilder optional_bool(std::string name, std::string description);
  ParamBuilder optional_int(std::string name, std::string description, std::string units = "");
  ParamBuilder optional_double(std::string name, std::string description, std::string units = "");
  ParamBuilder optional_string(std::string name, std::string description);
  ParamBuilder optional_list(std::string name, std::string description, std::string units = "");
  ParamBuilder optional_string_list(std::string name, std::string description);

  /// [name]: a nested table. Absent → validated as empty (defaults filled, required keys
  /// reported); `.optional()` makes an absent section not present, `.required()` an error.
  ParamBuilder add_section(std::string name, Schema schema, std::string description);
  /// [name] whose key `selector_key` names the alternative that validates the other keys.
  /// Required unless `.default_selection(...)` or `.optional()`.
  ParamBuilder add_selector_section(std::string name, std::string selector_key, SchemaAlternatives alternatives,
                                    std::string description);
  /// [[name]]: a list of tables, each validated by schema. Absent → empty list.
  ParamBuilder add_table_array(std::string name, Schema schema, std::string description);
  /// [[name]]: a list of tables, each selected by its own `selector_key`.
  ParamBuilder add_selector_table_array(std::string name, std::string selector_key, SchemaAlternatives alternatives,
                                        std::string description);
  /// The general form; the spec must be consistent (checked, Error otherwise).
  ParamBuilder add(ParamSpec spec);

  /// Appends other's parameters (shared options); a repeated name is an Error.
  void extend(const Schema& other);

  const std::vector<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(std::string_view name) const;
  /// Whether `xefg run --restart` may change the key at a dotted path ("time.end",
  /// "block[0].box"): the key or a section holding it is continuable (in any alternative).
  bool is_continuable(std::string_view key_path) const;
  std::vector<std::string> names() const;
  bool empty() const { return params_.empty(); }

  /// One line per key: `name (type, default, range or choices, units): description`, nested
  /// sections and alternatives indented below their key.
  std::string describe(int indent = 0) const;
  nlohmann::json to_json() const;

 private:
  friend class ParamBuilder;
  ParamBuilder add_value(std::string name, ParamType type, std::optional<ParamValue> default_value, bool required,
                         std::string description, std::string units);

  std::string description_;
  std::vector<ParamSpec> params_;
};

/// The alternatives of a selector section: a fixed map, or callbacks, so that a Registry can
/// offer its entries (including ones a plugin adds later). find returns nullptr for an unknown
/// name (a callback may instead throw InputError; validation adds the location).
class SchemaAlternatives {
 public:
  using NamesFunction = std::function<std::vector<std::string>()>;
  using FindFunction = std::function<const Schema*(std::string_view)>;

  SchemaAlternatives(std::map<std::string, Schema> alternatives);  // NOLINT: implicit on purpose
  SchemaAlternatives(std::initializer_list<std::pair<const std::string, Schema>> alternatives);
  /// kind names the alternatives in messages ("unknown approximation 'x'"); "" → section name.
  SchemaAlternatives(std::string kind, NamesFunction names, FindFunction find);

  const std::string& kind() const { return kind_; }
  std::vector<std::string> names() const { return names_(); }  // sorted
  const Schema* find(std::string_view name) const { return find_(name); }

 private:
  std::string kind_;
  NamesFunction names_;
  FindFunction find_;
};

/// `entries` with each alternative's schema preceded by the keys of `shared` (keys every
/// alternative takes: the [solver] keys of an elasticity solve, a shell's adaptivity loop before
/// its marker's own), composed when first asked for and kept while the alternatives live (a
/// validated scene holds pointers to them).
SchemaAlternatives with_shared_keys(const SchemaAlternatives& entries, Schema shared);

}  // namespace xefg
