// The interface of a marking strategy (as MFEM's ThresholdRefiner's marking): from the cell
// indicators η_K² to one refine flag per cell. Built-ins (Dörfler, maximum) register in
// register_adaptivity; plugins add theirs to Registries::markers, selected by
// [adaptivity] marking = "<name>". Invariant: mark returns eta2.size() flags.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace xefg {

class Marker {
 public:
  Marker() = default;
  Marker(const Marker&) = delete;
  Marker& operator=(const Marker&) = delete;
  virtual ~Marker() = default;

  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual std::vector<char> mark(std::span<const double> eta2) const = 0;
};

}  // namespace xefg
