// Marking strategies for adaptive refinement, on cell indicators η_K²: Dörfler's bulk criterion
// (Dörfler 1996: the fewest cells, largest first, whose η² sum reaches θ Σ η²) and the maximum
// strategy (every cell with η_K ≥ θ max η). θ ∈ (0, 1]; otherwise InputError. ThresholdMarker
// puts either behind the Marker interface (the registered "dorfler" and "maximum").
#pragma once

#include <span>
#include <string>
#include <vector>

#include "adaptivity/mark/marker.hpp"

namespace xefg {

enum class Marking { Dorfler, Maximum };
Marking parse_marking(const std::string& name);
std::string to_string(Marking marking);
std::vector<std::string> marking_names();

/// One flag per cell.
std::vector<char> mark_cells(std::span<const double> eta2, Marking marking, double theta);

class ThresholdMarker final : public Marker {
 public:
  /// InputError for θ outside (0, 1].
  ThresholdMarker(Marking marking, double theta);
  [[nodiscard]] std::string name() const override { return to_string(marking_); }
  [[nodiscard]] std::vector<char> mark(std::span<const double> eta2) const override {
    return mark_cells(eta2, marking_, theta_);
  }

 private:
  Marking marking_;
  double theta_;
};

}  // namespace xefg
