#include "framework/assembly/edge_multipliers.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "framework/mesh/reference_element.hpp"
#include "framework/quadrature/quadrature_scheme.hpp"

namespace xefg {

namespace {

// The unit direction of a facet of `boundary` with `node` as a vertex (face_nodes lists a face's
// two vertices first, then a quadratic face's mid-side node); nullopt when no facet has it.
std::optional<Vec<2>> facet_tangent_at(const Mesh<2>& mesh, const std::string& boundary, Index node) {
  for (const BoundaryFacet& facet : mesh.boundary(boundary)) {
    const auto cell = mesh.cell_nodes(facet.cell);
    const auto local = face_nodes(mesh.cell_type, facet.face);
    const auto at = [&](std::size_t m) { return cell[static_cast<std::size_t>(local[m])]; };
    const Index first = at(0), second = at(1);
    if (first == node || second == node) {
      const Vec<2> t = mesh.nodes[static_cast<std::size_t>(second)] - mesh.nodes[static_cast<std::size_t>(first)];
      return t.normalized();
    }
  }
  return std::nullopt;
}

// Whether d lies in the span of the columns of `values` (relative residual of the least-squares fit).
bool in_span(const Vec<3>& d, const std::vector<Vec<3>>& values) {
  if (values.empty()) return false;
  Eigen::Matrix<double, 3, Eigen::Dynamic> v(3, static_cast<Index>(values.size()));
  for (std::size_t j = 0; j < values.size(); ++j) v.col(static_cast<Index>(j)) = values[j];
  const Vec<3> fit = v * v.colPivHouseholderQr().solve(d);
  return (d - fit).norm() <= 1e-10 * d.norm();
}

}  // namespace

std::set<std::pair<std::size_t, Index>> implied_corner_slopes(const Mesh<2>& mesh,
                                                              const std::vector<EdgeConstraint>& constraints,
                                                              int n_components) {
  std::map<Index, std::set<std::string>> boundaries_at;
  for (const EdgeConstraint& c : constraints)
    for (const Index node : mesh.boundary_nodes(c.boundary)) boundaries_at[node].insert(c.boundary);
  const auto direction = [n_components](const EdgeConstraint& c, const Vec<2>& x) {
    Vec<3> d = c.direction ? c.direction(x) : Vec<3>::UnitX();
    for (int k = n_components; k < 3; ++k) d[k] = 0.0;
    return d;
  };
  std::set<std::pair<std::size_t, Index>> implied;
  for (const auto& [node, names] : boundaries_at) {
    if (names.size() < 2) continue;
    const Vec<2>& x = mesh.nodes[static_cast<std::size_t>(node)];
    std::map<std::string, std::vector<Vec<3>>> values;  // per boundary: its value rows' directions at x
    for (const EdgeConstraint& c : constraints)
      if (!c.slope && names.contains(c.boundary)) values[c.boundary].push_back(direction(c, x));
    for (std::size_t ci = 0; ci < constraints.size(); ++ci) {
      const EdgeConstraint& a = constraints[ci];
      if (!a.slope || !names.contains(a.boundary)) continue;
      const Vec<3> d = direction(a, x);
      const std::optional<Vec<2>> t_a = facet_tangent_at(mesh, a.boundary, node);
      if (!t_a) continue;  // no facet of A at the node: keep the row
      for (const std::string& b : names) {
        if (b == a.boundary || !in_span(d, values[b])) continue;
        const std::optional<Vec<2>> t_b = facet_tangent_at(mesh, b, node);
        if (!t_b) continue;
        // ∂/∂n_A is ±∂/∂t_B when the edges meet at a right angle; at another angle it is a
        // combination of ∂/∂t_A and ∂/∂t_B, and at none (collinear edges) it follows from neither.
        const double cosine = t_a->dot(*t_b), sine = cross(*t_a, *t_b);
        const bool right_angle = std::abs(cosine) < 1e-8;
        const bool at_an_angle = std::abs(sine) > 1e-8;
        if (right_angle || (at_an_angle && in_span(d, values[a.boundary]))) {
          implied.insert({ci, node});
          break;
        }
      }
    }
  }
  return implied;
}

EdgeRows edge_multiplier_rows(const Mesh<2>& mesh, const Approximation<2>& approximation, const DofMap& dofs,
                              const std::vector<EdgeConstraint>& constraints, int degree) {
  EdgeRows out;
  const int nc = dofs.n_components();
  std::map<std::tuple<std::size_t, Index>, Index> row_of;  // (constraint, facet node)
  const CellType ft = face_type(mesh.cell_type);
  const int n_face_nodes = cell_info(ft).n_nodes;
  const std::set<std::pair<std::size_t, Index>> implied = implied_corner_slopes(mesh, constraints, nc);
  PointValues<2> pv;
  for (std::size_t ci = 0; ci < constraints.size(); ++ci) {
    const EdgeConstraint& c = constraints[ci];
    const auto& facets = mesh.boundary(c.boundary);
    const FacetGauss<2> rule(mesh, c.boundary, degree);
    for (Index f = 0; f < rule.n_cells(); ++f) {
      rule.reinit(f, approximation, pv);
      for (int qp = 0; qp < pv.n_points(); ++qp) {
        const QuadraturePoint<2>& p = pv.point(qp);
        const BoundaryFacet& facet = facets[static_cast<std::size_t>(p.facet)];
        const auto cell = mesh.cell_nodes(facet.cell);
        const auto local = face_nodes(mesh.cell_type, facet.face);
        double psi[max_nodes_per_face], dpsi[max_nodes_per_face * 2];
        reference_shape(ft, p.face_s.data(), psi, dpsi);
        const Vec<3> d = c.direction ? c.direction(p.x) : Vec<3>::UnitX();
        const double g = c.value ? c.value(p.x) : 0.0;
        for (int m = 0; m < n_face_nodes; ++m) {
          const Index node = cell[static_cast<std::size_t>(local[static_cast<std::size_t>(m)])];
          if (c.slope && implied.contains({ci, node})) continue;
          const auto [it, added] = row_of.emplace(std::tuple{ci, node}, out.n_rows());
          if (added) {
            out.q.push_back(0.0);
            out.force_weight.push_back(Vec<3>::Zero());
            out.group_of.push_back(c.group);
          }
          const Index row = it->second;
          const auto r = static_cast<std::size_t>(row);
          const double wpsi = p.JxW * psi[m];
          out.q[r] += wpsi * g;
          if (!c.slope) out.force_weight[r] += wpsi * d;
          for (int b = 0; b < pv.n_shapes(); ++b) {
            const double s = c.slope ? pv.grad(b, qp).dot(p.normal) : pv.shape(b, qp);
            if (s == 0.0) continue;
            const Index id = pv.basis_ids()[static_cast<std::size_t>(b)];
            for (int k = 0; k < nc; ++k)
              if (d[k] != 0.0) out.g.emplace_back(row, dofs.dof(id, k), wpsi * d[k] * s);
          }
        }
      }
    }
  }
  return out;
}

void add_point_rows(const Approximation<2>& approximation, const DofMap& dofs,
                    const std::vector<PointConstraint>& points, EdgeRows& rows) {
  ShapeSet<2> at;
  for (const PointConstraint& c : points) {
    approximation.evaluate(c.at, {}, at);
    const Index row = rows.n_rows();
    rows.q.push_back(c.value);
    rows.force_weight.push_back(c.direction);
    rows.group_of.push_back(c.group);
    for (int i = 0; i < at.size(); ++i)
      for (int k = 0; k < dofs.n_components(); ++k)
        if (c.direction[k] != 0.0)
          rows.g.emplace_back(row, dofs.dof(at.ids[static_cast<std::size_t>(i)], k),
                              c.direction[k] * at.values[static_cast<std::size_t>(i)]);
  }
}

}  // namespace xefg
