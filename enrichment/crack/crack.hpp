// A crack in 2D: a polyline x_0 … x_m and its level sets (Stolarska et al. 2001, IJNME 51:943).
// φ(x) is the signed distance to the polyline extended straight beyond both ends, positive on
// the left of the direction x_0 → x_m; each tip has a frame (e1 ahead of the tip along its last segment, e2 = e1 turned
// +90°) and ψ(x) = (x − x_tip)·e1, so near a tip the crack is {φ = 0, ψ ≤ 0}. Either end may be
// a tip; an end that is not (an edge crack's mouth) should lie outside the body.
// Invariants: at least two points, no segment shorter than 1e-14 of the crack's extent, and the
// polyline does not intersect or touch itself (a closed one only where its ends join).
#pragma once

#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

struct TipFrame {
  Vec<2> origin = Vec<2>::Zero();
  Vec<2> e1 = Vec<2>::UnitX();  ///< ahead of the tip
  Vec<2> e2 = Vec<2>::UnitY();  ///< e1 turned by +90°
  /// Local coordinates (x − origin)·(e1, e2).
  [[nodiscard]] Vec<2> local(const Vec<2>& x) const {
    const Vec<2> d = x - origin;
    return {d.dot(e1), d.dot(e2)};
  }
  /// Polar coordinates (r, θ) in the frame, θ ∈ (−π, π]: the crack faces are θ = ±π.
  [[nodiscard]] Vec<2> polar(const Vec<2>& x) const;
  /// A local vector (v1, v2) in global coordinates.
  [[nodiscard]] Vec<2> global(const Vec<2>& v) const { return v[0] * e1 + v[1] * e2; }
};

class Crack {
 public:
  Crack(std::vector<Vec<2>> points, bool first_is_tip, bool last_is_tip);
  /// A closed polyline (a material interface): the last point joins the first, no tips, no
  /// extensions; φ > 0 on the left of the direction (outside for a clockwise loop).
  static Crack closed(std::vector<Vec<2>> points);
  [[nodiscard]] bool is_closed() const { return closed_; }

  [[nodiscard]] const std::vector<Vec<2>>& points() const { return points_; }
  [[nodiscard]] Index n_segments() const { return static_cast<Index>(points_.size()) - 1; }
  /// The tips (0, 1 or 2), the first end's first when it is one.
  [[nodiscard]] const std::vector<TipFrame>& tips() const { return tips_; }
  /// Which end each tip is: 0 for x_0, 1 for x_m.
  /// Signed distance to the polyline extended along its end segments (> 0 on the left), so the
  /// zero set continues straight beyond each end.
  [[nodiscard]] double phi(const Vec<2>& x) const { return phi(x, nullptr); }
  /// φ and, when `gradient` is given, ∇φ (the unit vector from the nearest crack point, signed;
  /// on the crack the normal of its segment).
  double phi(const Vec<2>& x, Vec<2>* gradient) const;
  /// Level-set polar coordinates at tip t (Stolarska et al. 2001): r = √(φ² + ψ²),
  /// θ = atan2(φ, ψ) ∈ (−π, π], so that θ = ±π follows the crack itself (kinks included), not
  /// the tip segment's line; with ∇r and ∇θ when asked. Equal to the tip frame's polar
  /// coordinates near a straight crack.
  Vec<2> level_set_polar(int tip, const Vec<2>& x, Vec<2>* grad_r = nullptr, Vec<2>* grad_theta = nullptr) const;
  /// +1 on the left (φ ≥ 0), −1 on the right.
  [[nodiscard]] double side(const Vec<2>& x) const { return phi(x) >= 0.0 ? 1.0 : -1.0; }
  [[nodiscard]] double length() const;
  /// Moves tip t forward by `increment` in the direction at angle `theta` to its e1 (a new
  /// segment; crack growth).
  void extend(int tip, double increment, double theta);

 private:
  void update_tips();
  /// InputError naming the segments when two of them meet (beyond a shared joint).
  void check_not_self_intersecting(double tolerance) const;
  std::vector<Vec<2>> points_;
  bool first_is_tip_, last_is_tip_;
  bool closed_ = false;
  std::vector<TipFrame> tips_;
  std::vector<int> tip_ends_;
};

}  // namespace xefg
