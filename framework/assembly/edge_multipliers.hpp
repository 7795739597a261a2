// Essential conditions on named boundary edges of a 2D domain by Lagrange multipliers on the
// edges' facet basis ψ (linear on the facets): each constraint is a functional of the unknowns'
// components along a direction d(x) — its value, Σ_k d_k u_k = g, or its normal slope,
// Σ_k d_k ∂u_k/∂n = g — and gives one row per (constraint, facet node):
//   G_r,(I,k) = ∫_Γ ψ_r d_k φ_I   (or ∂φ_I/∂n),   q_r = ∫_Γ ψ_r g.
// A plate's w and ∂w/∂n (one component), a shell's displacement components and the rotation
// about a symmetry edge (d = a₃) are such rows. At a node that two constrained boundaries A and
// B share (a corner), A's slope row is left out when B's value rows imply it: d in the span of
// B's value directions there, and the edges at a right angle (∂/∂n_A = ±∂/∂t_B) or d also in A's
// value span (never where the edges are collinear). A clamped plate's corner is such; a corner of
// two symmetry planes is not, and dropping its rotation rows there softens the shell at a load on
// that corner. Value directions are taken as constant along an edge (fixed axes, as the apps
// give), and an edge's direction at the corner is its facet's chord (a curved edge's chord is not
// its tangent: a right angle to an arc reads as another angle, and the row stays). Invariant: for value rows,
// Σ_r λ_r ∫ψ_r d is the force the edge takes (K's null space holds the translations).
#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include "framework/approx/approximation.hpp"
#include "framework/field/dof_map.hpp"
#include "framework/mesh/mesh.hpp"

namespace xefg {

struct EdgeConstraint {
  std::string boundary;
  bool slope = false;                                ///< false: the value; true: ∂/∂n (outward)
  std::function<Vec<3>(const Vec<2>& x)> direction;  ///< d (its first n_components entries)
  std::function<double(const Vec<2>& x)> value;      ///< g; empty: 0
  int group = 0;                                     ///< reactions are summed per group
};

struct EdgeRows {
  std::vector<Eigen::Triplet<double, Index>> g;  ///< (row, field dof, value)
  std::vector<double> q;
  std::vector<Vec<3>> force_weight;  ///< per row: ∫ψ_r d for value rows, 0 for slope rows
  std::vector<int> group_of;         ///< per row
  [[nodiscard]] Index n_rows() const { return static_cast<Index>(q.size()); }
};

/// A component held at one point (a support against a rigid motion that no edge holds, such as
/// the pinched hemisphere's axial translation): one row Σ_k d_k u_k(x) = g.
struct PointConstraint {
  Vec<2> at = Vec<2>::Zero();
  Vec<3> direction = Vec<3>::UnitX();
  double value = 0.0;
  int group = 0;
};

/// The (constraint index, corner node) pairs whose slope row the other edge's value rows imply.
std::set<std::pair<std::size_t, Index>> implied_corner_slopes(const Mesh<2>& mesh,
                                                              const std::vector<EdgeConstraint>& constraints,
                                                              int n_components);

/// The rows of every constraint, integrated by Gauss of `degree` on the edges' facets.
EdgeRows edge_multiplier_rows(const Mesh<2>& mesh, const Approximation<2>& approximation, const DofMap& dofs,
                              const std::vector<EdgeConstraint>& constraints, int degree);
/// Appends one row per point constraint (force weight d: a point's reaction is λ d).
void add_point_rows(const Approximation<2>& approximation, const DofMap& dofs,
                    const std::vector<PointConstraint>& points, EdgeRows& rows);

}  // namespace xefg
