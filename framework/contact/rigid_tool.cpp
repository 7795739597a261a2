#include "framework/contact/rigid_tool.hpp"

#include <limits>

#include "framework/core/error.hpp"

namespace xefg {

template <int dim>
PlaneTool<dim>::PlaneTool(std::string name, const Vec<dim>& point, const Vec<dim>& normal, ToolMotion<dim> motion)
    : name_(std::move(name)), point_(point), normal_(normal.normalized()), motion_(std::move(motion)) {
  if (!(normal.norm() > 0.0)) throw InputError("tool '" + name_ + "': the plane's normal must not be zero");
}

template <int dim>
double PlaneTool<dim>::distance(const Vec<dim>& x, double t, Vec<dim>& normal) const {
  normal = normal_;
  const Vec<dim> p = motion_ ? Vec<dim>(point_ + motion_(t)) : point_;
  return normal_.dot(x - p);
}

PolylineTool::PolylineTool(std::string name, std::vector<Vec<2>> vertices, ToolMotion<2> motion)
    : name_(std::move(name)), vertices_(std::move(vertices)), motion_(std::move(motion)) {
  if (vertices_.size() < 2) throw InputError("tool '" + name_ + "': a polyline needs at least two vertices");
}

double PolylineTool::distance(const Vec<2>& x, double t, Vec<2>& normal) const {
  const Vec<2> y = motion_ ? Vec<2>(x - motion_(t)) : x;
  auto right_normal = [&](std::size_t i) {  // of segment i: out of the tool (the tool is on the left)
    const Vec<2> e = vertices_[i + 1] - vertices_[i];
    return Vec<2>(Vec<2>(e[1], -e[0]).normalized());
  };
  double best = std::numeric_limits<double>::infinity();
  Vec<2> closest = vertices_.front(), pseudo = right_normal(0);
  for (std::size_t i = 0; i + 1 < vertices_.size(); ++i) {
    const Vec<2> a = vertices_[i], e = vertices_[i + 1] - a;
    const double s = std::clamp((y - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vec<2> c = a + s * e;
    const double d = (y - c).norm();
    if (d < best) {
      best = d, closest = c, pseudo = right_normal(i);
      // At an interior vertex the side comes from the mean of the two segments' normals.
      if (s <= 0.0 && i > 0) pseudo = (pseudo + right_normal(i - 1)).normalized();
      if (s >= 1.0 && i + 2 < vertices_.size()) pseudo = (pseudo + right_normal(i + 1)).normalized();
    }
  }
  const double sign = (y - closest).dot(pseudo) >= 0.0 ? 1.0 : -1.0;
  normal = best > 1e-14 ? Vec<2>((y - closest) / best * sign) : pseudo;
  return sign * best;
}

template class PlaneTool<2>;
template class PlaneTool<3>;

}  // namespace xefg
