// Rigid tools of forming processes (platens, punches, dies): a surface moved by a prescribed
// motion, seen by contact terms through its signed distance. Invariant: distance() > 0 outside
// the tool (where the body may be), < 0 inside it, and the normal is the unit outward normal of
// the tool's surface at the closest point (pointing into the body's side).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

template <int dim>
class RigidTool {
 public:
  virtual ~RigidTool() = default;
  /// Signed distance of x from the surface at load time t, and the surface normal there.
  [[nodiscard]] virtual double distance(const Vec<dim>& x, double t, Vec<dim>& normal) const = 0;
  [[nodiscard]] virtual std::string name() const = 0;
  /// The tool's translation at load time t (x − translation(t) is a point in the tool's frame).
  [[nodiscard]] virtual Vec<dim> translation(double t) const = 0;
};

/// A translated rigid body's motion: its displacement at load time t.
template <int dim>
using ToolMotion = std::function<Vec<dim>(double t)>;

/// A flat platen: the half-space n·(x − p(t)) < 0 is the tool, p(t) = p0 + motion(t).
template <int dim>
class PlaneTool final : public RigidTool<dim> {
 public:
  PlaneTool(std::string name, const Vec<dim>& point, const Vec<dim>& normal, ToolMotion<dim> motion);
  [[nodiscard]] double distance(const Vec<dim>& x, double t, Vec<dim>& normal) const override;
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] Vec<dim> translation(double t) const override { return motion_ ? motion_(t) : Vec<dim>::Zero(); }

 private:
  std::string name_;
  Vec<dim> point_, normal_;
  ToolMotion<dim> motion_;
};

/// A 2D die profile: a polyline whose left side (walking from vertex to vertex) is the tool;
/// the signed distance is that of the closest segment, its sign from the side (Jones 1995's
/// pseudo-normal at the vertices keeps it continuous), translated by motion(t).
class PolylineTool final : public RigidTool<2> {
 public:
  PolylineTool(std::string name, std::vector<Vec<2>> vertices, ToolMotion<2> motion);
  [[nodiscard]] double distance(const Vec<2>& x, double t, Vec<2>& normal) const override;
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] Vec<2> translation(double t) const override { return motion_ ? motion_(t) : Vec<2>::Zero(); }

 private:
  std::string name_;
  std::vector<Vec<2>> vertices_;
  ToolMotion<2> motion_;
};

extern template class PlaneTool<2>;
extern template class PlaneTool<3>;

}  // namespace xefg
