// Name suggestions for error messages ("did you mean 'dilation'?"), shared by scene validation
// and the registries. Distances are optimal-string-alignment (Damerau-Levenshtein with adjacent
// transpositions), case-insensitive; a suggestion is made only when the names are close.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace xefg {

/// Optimal-string-alignment distance between a and b, ignoring ASCII case.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate closest to name, or "" when none is reasonably close (at most one edit per
/// three characters, at least one), or a unique-prefix completion for names of 3+ characters.
/// Ties go to the earliest candidate.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

/// Text the user gave, as messages show it: control characters (ESC, NUL, C1 controls)
/// escaped as \u001b, so nothing reaches the terminal raw and a NUL cuts no message; at most
/// 120 characters, longer text cut with its length said ("aaaa... (10485760 characters)"), so
/// an error never echoes a huge value. Every message that echoes user text goes through it.
std::string shown(std::string_view text);

/// A whole message as the terminal gets it: control characters escaped like shown's, newlines
/// (between the issues of one message) kept, nothing cut. The CLI prints every error through it.
std::string printable(std::string_view text);

/// "; did you mean 'x'?" when nearest_name finds one, else "".
std::string did_you_mean_suffix(std::string_view name, const std::vector<std::string>& candidates);

/// The names joined by separator: "a, b, c".
std::string join_names(const std::vector<std::string>& names, std::string_view separator = ", ");

/// "unknown <kind> '<name>'; known: a, b, c; did you mean 'a'?" (OpenFOAM's unknown-name
/// message), or "unknown <kind> '<name>'; none are registered" when known is empty.
std::string unknown_name_message(std::string_view kind, std::string_view name, const std::vector<std::string>& known);

}  // namespace xefg
