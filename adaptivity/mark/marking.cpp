#include "adaptivity/mark/marking.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "framework/core/enum_names.hpp"
#include "framework/core/error.hpp"

namespace xefg {

namespace {
constexpr std::array<EnumName<Marking>, 2> marking_table{
    {{Marking::Dorfler, "dorfler"}, {Marking::Maximum, "maximum"}}};
}  // namespace

Marking parse_marking(const std::string& name) {
  return parse_enum(marking_table, name, "marking");
}
std::string to_string(Marking marking) {
  return enum_name(marking_table, marking);
}
std::vector<std::string> marking_names() {
  return enum_names(marking_table);
}

namespace {
void check_theta(double theta) {
  if (!(theta > 0.0 && theta <= 1.0))
    throw InputError("marking: theta = " + std::to_string(theta) + " is not in (0, 1]");
}
}  // namespace

ThresholdMarker::ThresholdMarker(Marking marking, double theta) : marking_(marking), theta_(theta) {
  check_theta(theta);
}

std::vector<char> mark_cells(std::span<const double> eta2, Marking marking, double theta) {
  check_theta(theta);
  std::vector<char> marked(eta2.size(), 0);
  if (eta2.empty()) return marked;
  if (marking == Marking::Maximum) {
    const double top = *std::max_element(eta2.begin(), eta2.end());
    for (std::size_t c = 0; c < eta2.size(); ++c) marked[c] = std::sqrt(eta2[c]) >= theta * std::sqrt(top);
    return marked;
  }
  std::vector<std::size_t> order(eta2.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return eta2[a] > eta2[b] || (eta2[a] == eta2[b] && a < b); });
  const double total = std::accumulate(eta2.begin(), eta2.end(), 0.0);
  double sum = 0.0;
  for (const std::size_t c : order) {
    if (sum >= theta * total) break;
    marked[c] = 1;
    sum += eta2[c];
  }
  return marked;
}

}  // namespace xefg
