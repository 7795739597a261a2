// A typed registry for one interface (approximations, quadratures, ...): name → one-line
// description, parameter Schema and factory. Scenes select entries by name; an unknown name
// fails with the known ones and a suggestion (OpenFOAM's functionObject::New).
// Invariants: names are unique; entries are never removed, so references stay valid while the
// registry lives (alternatives() shares the entries, so it also survives a move).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"
#include "framework/io/schema.hpp"

namespace xefg {

template <class Factory>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    Schema schema;
    Factory factory;
    /// Runs in a distributed launch (mpirun -n P, P > 1): an app whose run is partitioned, a
    /// solver or BC method that the partitioned solve can use. Others are refused there.
    bool distributed = false;
  };

  /// kind names the interface in messages: "approximation".
  explicit Registry(std::string kind) : kind_(std::move(kind)), entries_(std::make_shared<Map>()) {}

  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  Registry(Registry&&) noexcept = default;
  Registry& operator=(Registry&&) noexcept = default;
  ~Registry() = default;

  /// A repeated name is an Error (two modules or plugins claiming one name). The new entry, for
  /// its properties (distributed).
  Entry& add(std::string name, std::string description, Schema schema, Factory factory) {
    if (name.empty()) throw Error("registry of " + kind_ + "s: an entry without a name");
    if (entries_->find(name) != entries_->end())
      throw Error("duplicate " + kind_ + " '" + name + "': already registered (by another module or plugin)");
    if (schema.description().empty()) schema.set_description(description);
    Entry entry{name, std::move(description), std::move(schema), std::move(factory)};
    return entries_->emplace(std::move(name), std::move(entry)).first->second;
  }

  /// InputError "unknown approximation 'efgg'; known: efg, fem-q4; did you mean 'efg'?"
  const Entry& get(std::string_view name) const {
    const auto it = entries_->find(name);
    if (it == entries_->end()) throw InputError(unknown_name_message(kind_, name, names()));
    return it->second;
  }

  bool contains(std::string_view name) const { return entries_->find(name) != entries_->end(); }

  /// Sorted.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_->size());
    for (const auto& [name, entry] : *entries_) out.push_back(name);
    return out;
  }

  /// names() as a function that stays valid when the registry is moved (for lazy choices).
  std::function<std::vector<std::string>()> names_function() const {
    std::shared_ptr<const Map> entries = entries_;
    return [entries] {
      std::vector<std::string> out;
      for (const auto& [name, entry] : *entries) out.push_back(name);
      return out;
    };
  }

  std::size_t size() const { return entries_->size(); }
  const std::string& kind() const { return kind_; }

  /// The entries' schemas as the alternatives of a selector section, read at validation time
  /// (so entries a plugin adds later are included): `s.add_selector_section("method", "type",
  /// registries.approximations.alternatives(), "...")`.
  SchemaAlternatives alternatives() const {
    return alternatives([](const Entry&) { return true; });
  }
  /// Only the entries `keep` accepts (e.g. the methods that have a 2D form), so that a scene,
  /// `xefg describe` and the "known:" lists offer only what runs.
  SchemaAlternatives alternatives(std::function<bool(const Entry&)> keep) const {
    std::shared_ptr<const Map> entries = entries_;
    return SchemaAlternatives(
        kind_,
        [entries, keep] {
          std::vector<std::string> out;
          for (const auto& [name, entry] : *entries)
            if (keep(entry)) out.push_back(name);
          return out;
        },
        [entries, keep](std::string_view name) -> const Schema* {
          const auto it = entries->find(name);
          return it == entries->end() || !keep(it->second) ? nullptr : &it->second.schema;
        });
  }

 private:
  using Map = std::map<std::string, Entry, std::less<>>;
  std::string kind_;
  std::shared_ptr<Map> entries_;
};

}  // namespace xefg
