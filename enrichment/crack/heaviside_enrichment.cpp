#include "enrichment/crack/heaviside_enrichment.hpp"

#include <algorithm>
#include <cmath>

#include "enrichment/crack/crack_enrichment.hpp"
#include "enrichment/crack/crack_functions.hpp"
#include "framework/approx/lagrange_fe.hpp"
#include "framework/core/error.hpp"

namespace xefg {

namespace {

// Whether the crack separates material inside some cell: a cut or tip cell with sub-triangles on
// both of its sides.
bool splits_a_cell(const CrackCells& cells) {
  for (Index c = 0; c < cells.mesh().n_cells(); ++c) {
    const auto sides = cells.sides(c);
    if (std::find(sides.begin(), sides.end(), 1) != sides.end() &&
        std::find(sides.begin(), sides.end(), -1) != sides.end())
      return true;
  }
  return false;
}

}  // namespace

HeavisideEnrichment::HeavisideEnrichment(double sliver) : sliver_(sliver) {
  if (!(sliver >= 0.0 && sliver < 0.5)) throw InputError("sliver fraction must lie in [0, 0.5)");
}

std::vector<std::array<double, 2>> split_support_areas(const EnrichmentSite& site) {
  const Approximation<2>& base = site.base;
  const Mesh<2>& mesh = site.cells.mesh();
  const Crack& crack = site.cells.crack();
  const Index n_nodal = site.n_nodal;
  // For FE that is the area of the node's cells; an MLS support that a cut cell touches but the
  // crack misses gets a zero fraction.
  std::vector<std::array<double, 2>> mass(static_cast<std::size_t>(n_nodal), {0.0, 0.0});
  std::vector<QuadraturePoint<2>> points;
  std::vector<Index> ids;
  ShapeSet<2> shapes;
  auto accumulate = [&](const Vec<2>& x, const PointHint<2>& hint, double w, int side) {
    base.evaluate(x, hint, shapes);
    for (int i = 0; i < shapes.size(); ++i) {
      const Index I = shapes.ids[static_cast<std::size_t>(i)];
      if (I < n_nodal && site.split(I))
        if (shapes.values[static_cast<std::size_t>(i)] != 0.0)
          mass[static_cast<std::size_t>(I)][static_cast<std::size_t>(side)] += w;
    }
  };
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    site.scheme.cell_support(c, base, ids);
    if (std::none_of(ids.begin(), ids.end(), [&](Index I) { return I < n_nodal && site.split(I); })) continue;
    if (site.cells.kind(c) == CrackCells::Kind::uncut) {
      site.scheme.cell_points(c, points);
      Vec<2> centroid = Vec<2>::Zero();
      for (const auto& q : points) centroid += q.x / static_cast<double>(points.size());
      const int side = crack.side(centroid) > 0 ? 0 : 1;
      for (const auto& q : points) accumulate(q.x, q.hint, q.JxW, side);
      continue;
    }
    const auto tri = site.cells.triangles(c);
    const auto sides = site.cells.sides(c);
    for (std::size_t t = 0; t < tri.size(); ++t) {
      const double area = 0.5 * std::abs((tri[t][1] - tri[t][0])[0] * (tri[t][2] - tri[t][0])[1] -
                                         (tri[t][1] - tri[t][0])[1] * (tri[t][2] - tri[t][0])[0]);
      for (int e = 0; e < 3; ++e) {
        // (2/3, 1/6, 1/6) and its rotations: interior points, exact for quadratics.
        const Vec<2> x = (4.0 * tri[t][static_cast<std::size_t>(e)] + tri[t][static_cast<std::size_t>((e + 1) % 3)] +
                          tri[t][static_cast<std::size_t>((e + 2) % 3)]) /
                         6.0;
        const auto xi = inverse_cell_map(mesh, c, x, 1e-8);
        accumulate(x, xi ? PointHint<2>{c, *xi} : PointHint<2>{}, area / 3.0, sides[t] > 0 ? 0 : 1);
      }
    }
  }
  return mass;
}

void HeavisideEnrichment::enrich(EnrichmentSite& site, std::vector<EnrichmentFamily<2>>& families,
                                 CrackEnrichmentReport& report) const {
  const std::vector<std::array<double, 2>> mass = split_support_areas(site);
  EnrichmentFamily<2> h;
  h.functions = std::make_shared<HeavisideFunction>(site.cells.crack());
  for (Index I = 0; I < site.n_nodal; ++I) {
    const auto Is = static_cast<std::size_t>(I);
    if (!site.split(I) || site.near_any_tip(I)) continue;
    const double total = mass[Is][0] + mass[Is][1];
    if (!(std::min(mass[Is][0], mass[Is][1]) > sliver_ * total)) {
      ++report.dropped_slivers;
      continue;
    }
    h.nodes.push_back(I);
  }
  report.heaviside_nodes += static_cast<Index>(h.nodes.size());
  if (h.nodes.empty() && !splits_a_cell(site.cells))
    throw InputError(
        "the crack cuts no cell's interior and splits no node's support: it runs along the boundary "
        "(or outside the body), where it separates no material (a crack must run through the body)");
  families.push_back(std::move(h));
}

}  // namespace xefg
