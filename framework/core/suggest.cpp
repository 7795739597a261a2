#include "framework/core/suggest.hpp"

#include <algorithm>
#include <cctype>

namespace xefg {

namespace {

char lower(char c) {
  return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  // Three rows suffice for the transposition term d(i-2, j-2).
  std::vector<std::size_t> two_back(m + 1), previous(m + 1), current(m + 1);
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1;
      std::size_t d = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
        d = std::min(d, two_back[j - 2] + 1);
      current[j] = d;
    }
    std::swap(two_back, previous);
    std::swap(previous, current);
  }
  return previous[m];
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  std::size_t best_distance = 0;
  for (const auto& candidate : candidates) {
    if (candidate == name) continue;
    const std::size_t d = edit_distance(name, candidate);
    const std::size_t longest = std::max(name.size(), candidate.size());
    const std::size_t allowed = std::max<std::size_t>(1, longest / 3);
    // d == 0 is a case-only difference, always worth suggesting; otherwise the names must be
    // close, and replacing every character of a short name is no suggestion ('E' -> 'G').
    if (d != 0 && (d > allowed || d >= name.size())) continue;
    if (best == nullptr || d < best_distance) {
      best = &candidate;
      best_distance = d;
    }
  }
  if (best != nullptr) return *best;
  if (name.size() >= 3) {
    const std::string* completion = nullptr;
    for (const auto& candidate : candidates) {
      if (candidate.size() > name.size() && candidate.compare(0, name.size(), name) == 0) {
        if (completion != nullptr) return {};  // ambiguous prefix
        completion = &candidate;
      }
    }
    if (completion != nullptr) return *completion;
  }
  return {};
}

namespace {

// Appends text up to byte `limit` to out, control characters escaped (\u001b), newlines kept
// when keep_newlines; returns where it stopped.
std::size_t append_escaped(std::string& out, std::string_view text, std::size_t limit, bool keep_newlines) {
  static constexpr char hex[] = "0123456789abcdef";
  std::size_t k = 0;
  for (; k < text.size() && k < limit; ++k) {
    const auto c = static_cast<unsigned char>(text[k]);
    // C1 controls (U+0080..U+009F) are 0xC2 0x80..0x9F in UTF-8; terminals obey some of them.
    const bool c1 = c == 0xc2 && k + 1 < text.size() && static_cast<unsigned char>(text[k + 1]) >= 0x80 &&
                    static_cast<unsigned char>(text[k + 1]) <= 0x9f;
    if ((c < 0x20 && !(keep_newlines && c == '\n')) || c == 0x7f || c1) {
      const unsigned code = c1 ? static_cast<unsigned char>(text[++k]) : c;
      out += "\\u00";
      out += hex[code >> 4];
      out += hex[code & 0xf];
    } else {
      out += static_cast<char>(c);
    }
  }
  return k;
}

}  // namespace

std::string shown(std::string_view text) {
  constexpr std::size_t max_shown = 120;
  std::string out;
  const std::size_t k = append_escaped(out, text, max_shown, false);
  if (k >= text.size()) return out;
  // Cut at a character boundary: never half of a UTF-8 sequence.
  if ((static_cast<unsigned char>(text[k]) & 0xc0) == 0x80) {
    while (!out.empty() && (static_cast<unsigned char>(out.back()) & 0xc0) == 0x80) out.pop_back();
    if (!out.empty()) out.pop_back();  // the lead byte
  }
  return out + "... (" + std::to_string(text.size()) + " characters)";
}

std::string printable(std::string_view text) {
  std::string out;
  append_escaped(out, text, text.size(), true);
  return out;
}

std::string did_you_mean_suffix(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string nearest = nearest_name(name, candidates);
  if (nearest.empty()) return {};
  return "; did you mean '" + nearest + "'?";
}

std::string join_names(const std::vector<std::string>& names, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += separator;
    out += names[i];
  }
  return out;
}

std::string unknown_name_message(std::string_view kind, std::string_view name_given,
                                 const std::vector<std::string>& known) {
  const std::string name = shown(name_given);
  std::string message = "unknown " + std::string(kind) + " '" + std::string(name) + "'";
  if (known.empty()) return message + "; none are registered";
  return message + "; known: " + join_names(known) + did_you_mean_suffix(name, known);
}

}  // namespace xefg
