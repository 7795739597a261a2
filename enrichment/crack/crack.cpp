#include "enrichment/crack/crack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "framework/core/error.hpp"

namespace xefg {

Vec<2> TipFrame::polar(const Vec<2>& x) const {
  const Vec<2> l = local(x);
  double theta = std::atan2(l[1], l[0]);
  if (theta <= -std::numbers::pi) theta = std::numbers::pi;
  return {l.norm(), theta};
}

Crack::Crack(std::vector<Vec<2>> points, bool first_is_tip, bool last_is_tip)
    : points_(std::move(points)), first_is_tip_(first_is_tip), last_is_tip_(last_is_tip) {
  if (points_.size() < 2) throw InputError("a crack needs at least two points");
  double extent = 0.0;
  for (const auto& p : points_) {
    if (!p.allFinite()) throw InputError("a crack point is not finite");
    extent = std::max(extent, (p - points_.front()).norm());
  }
  for (std::size_t i = 0; i + 1 < points_.size(); ++i)
    if ((points_[i + 1] - points_[i]).norm() <= 1e-14 * extent || extent == 0.0)
      throw InputError("crack segment " + std::to_string(i) + " has zero length");
  check_not_self_intersecting(1e-12 * extent);
  update_tips();
}

namespace {

// Whether the closed segments ab and cd share a point (crossing or touching), with distances
// below `tolerance` taken as contact.
bool segments_meet(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c, const Vec<2>& d, double tolerance) {
  const double ab = (b - a).norm(), cd = (d - c).norm();
  const double c_side = cross(b - a, c - a) / ab, d_side = cross(b - a, d - a) / ab;
  const double a_side = cross(d - c, a - c) / cd, b_side = cross(d - c, b - c) / cd;
  if (((c_side > tolerance && d_side < -tolerance) || (c_side < -tolerance && d_side > tolerance)) &&
      ((a_side > tolerance && b_side < -tolerance) || (a_side < -tolerance && b_side > tolerance)))
    return true;  // a proper crossing
  // Touching: an end within the tolerance of the other segment.
  const auto near = [tolerance](const Vec<2>& p, const Vec<2>& s0, const Vec<2>& s1) {
    const Vec<2> t = s1 - s0;
    const double u = std::clamp((p - s0).dot(t) / t.squaredNorm(), 0.0, 1.0);
    return (p - (s0 + u * t)).norm() <= tolerance;
  };
  return near(a, c, d) || near(b, c, d) || near(c, a, b) || near(d, a, b);
}

}  // namespace

void Crack::check_not_self_intersecting(double tolerance) const {
  const std::size_t m = points_.size() - 1;
  const bool loop = points_.front() == points_.back();  // Crack::closed's polyline
  for (std::size_t i = 0; i < m; ++i) {
    const Vec<2>& a = points_[i];
    const Vec<2>& b = points_[i + 1];
    // Consecutive segments share their joint: they meet elsewhere only by folding back on themselves.
    const std::size_t next = (i + 1 < m) ? i + 1 : (loop ? 0 : m);
    if (next < m && next != i) {
      const Vec<2> t0 = (b - a).normalized(), t1 = (points_[next + 1] - points_[next]).normalized();
      if (std::abs(cross(t0, t1)) <= 1e-12 && t0.dot(t1) < 0.0)
        throw InputError("the crack folds back on itself: segments " + std::to_string(i) + " and " +
                         std::to_string(next) + " overlap (a crack polyline must not intersect itself)");
    }
    for (std::size_t j = i + 2; j < m; ++j) {
      if (loop && i == 0 && j + 1 == m) continue;  // the loop's last segment joins its first
      if (segments_meet(a, b, points_[j], points_[j + 1], tolerance)) {
        std::ostringstream where;
        where << "segments " << i << " ((" << a[0] << ", " << a[1] << ") to (" << b[0] << ", " << b[1] << ")) and " << j
              << " ((" << points_[j][0] << ", " << points_[j][1] << ") to (" << points_[j + 1][0] << ", "
              << points_[j + 1][1] << ")) of the crack meet";
        throw InputError(where.str() + "; a crack polyline must not intersect itself");
      }
    }
  }
}

Crack Crack::closed(std::vector<Vec<2>> points) {
  if (points.size() < 3) throw InputError("a closed polyline needs at least three points");
  points.push_back(points.front());
  Crack c(std::move(points), false, false);
  c.closed_ = true;
  return c;
}

void Crack::update_tips() {
  tips_.clear();
  tip_ends_.clear();
  const std::size_t m = points_.size() - 1;
  auto frame = [](const Vec<2>& tip, const Vec<2>& behind) {
    TipFrame f;
    f.origin = tip;
    f.e1 = (tip - behind).normalized();
    f.e2 = Vec<2>(-f.e1[1], f.e1[0]);
    return f;
  };
  if (first_is_tip_) tips_.push_back(frame(points_[0], points_[1])), tip_ends_.push_back(0);
  if (last_is_tip_) tips_.push_back(frame(points_[m], points_[m - 1])), tip_ends_.push_back(1);
}

double Crack::phi(const Vec<2>& x, Vec<2>* gradient) const {
  // Nearest feature: a segment (its line's signed distance, computed as cross(t̂, x − a), and its
  // normal: exact near the zero set, where the direction x − nearest is round-off), or an
  // interior vertex (signed by the mean of its two segments' normals, the pseudo-normal; the
  // gradient is the unit vector from the vertex). The end segments extend beyond the ends.
  constexpr double inf = std::numeric_limits<double>::infinity();
  double best = inf, value = 0.0;
  Vec<2> grad = Vec<2>::UnitY();
  const std::size_t m = points_.size() - 1;
  for (std::size_t s = 0; s < m; ++s) {
    const Vec<2>& a = points_[s];
    const Vec<2> t = points_[s + 1] - a;
    const double len2 = t.squaredNorm();
    const double u =
        std::clamp((x - a).dot(t) / len2, s == 0 && !closed_ ? -inf : 0.0, s + 1 == m && !closed_ ? inf : 1.0);
    const double d = (x - (a + u * t)).norm();
    if (d >= best) continue;
    best = d;
    const bool interior_vertex = (u <= 0.0 && (s > 0 || closed_)) || (u >= 1.0 && (s + 1 < m || closed_));
    if (!interior_vertex) {
      const Vec<2> n = Vec<2>(-t[1], t[0]) / std::sqrt(len2);
      value = n.dot(x - a);
      grad = n;
    } else {
      // Vertex v with its neighbours (wrapping round a closed polyline, whose last point is the first).
      std::size_t v = u <= 0.0 ? s : s + 1;
      if (closed_ && v == m) v = 0;
      const std::size_t prev = v == 0 ? m - 1 : v - 1, next = v + 1;
      const Vec<2> t0 = (points_[v] - points_[prev]).normalized(), t1 = (points_[next] - points_[v]).normalized();
      const Vec<2> pseudo = Vec<2>(-t0[1], t0[0]) + Vec<2>(-t1[1], t1[0]);
      const double sign = pseudo.dot(x - points_[v]) >= 0.0 ? 1.0 : -1.0;
      value = sign * d;
      grad = d > 1e-12 * (points_[next] - points_[prev]).norm() ? Vec<2>(sign * (x - points_[v]) / d)
                                                                : Vec<2>(pseudo.normalized());
    }
  }
  if (gradient) *gradient = grad;
  return value;
}

Vec<2> Crack::level_set_polar(int tip, const Vec<2>& x, Vec<2>* grad_r, Vec<2>* grad_theta) const {
  const TipFrame& f = tips_[static_cast<std::size_t>(tip)];
  Vec<2> dphi;
  const double p = phi(x, &dphi), q = (x - f.origin).dot(f.e1);
  const double r = std::hypot(p, q);
  double theta = std::atan2(p, q);
  if (theta <= -std::numbers::pi) theta = std::numbers::pi;
  if (r > 0.0) {
    if (grad_r) *grad_r = (p * dphi + q * f.e1) / r;
    if (grad_theta) *grad_theta = (q * dphi - p * f.e1) / (r * r);
  } else {
    if (grad_r) grad_r->setZero();
    if (grad_theta) grad_theta->setZero();
  }
  return {r, theta};
}

double Crack::length() const {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) l += (points_[i + 1] - points_[i]).norm();
  return l;
}

void Crack::extend(int tip, double increment, double theta) {
  const TipFrame& f = tips_.at(static_cast<std::size_t>(tip));
  const Vec<2> next = f.origin + increment * (std::cos(theta) * f.e1 + std::sin(theta) * f.e2);
  if (tip_ends_[static_cast<std::size_t>(tip)] == 0)
    points_.insert(points_.begin(), next);
  else
    points_.push_back(next);
  update_tips();
}

}  // namespace xefg
