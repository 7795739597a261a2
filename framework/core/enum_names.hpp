// Name ↔ enum tables: one definition per enum (a constexpr array of {value, name}) from which
// parsing, printing and the list of choices follow, so they cannot drift apart.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "framework/core/error.hpp"
#include "framework/core/suggest.hpp"

namespace xefg {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The value named `name`; InputError "unknown <kind> 'x'; known: a, b; did you mean 'a'?".
template <class E, std::size_t N>
E parse_enum(const std::array<EnumName<E>, N>& table, std::string_view name, std::string_view kind) {
  for (const auto& e : table)
    if (e.name == name) return e.value;
  std::vector<std::string> known;
  for (const auto& e : table) known.emplace_back(e.name);
  throw InputError(unknown_name_message(kind, name, known));
}

template <class E, std::size_t N>
std::string enum_name(const std::array<EnumName<E>, N>& table, E value) {
  for (const auto& e : table)
    if (e.value == value) return std::string(e.name);
  return "?";
}

/// The names in table order (for schema choices).
template <class E, std::size_t N>
std::vector<std::string> enum_names(const std::array<EnumName<E>, N>& table) {
  std::vector<std::string> out;
  for (const auto& e : table) out.emplace_back(e.name);
  return out;
}

}  // namespace xefg
