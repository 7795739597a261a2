#include "enrichment/crack/crack_enrichment.hpp"

#include <algorithm>
#include <cmath>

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

std::unique_ptr<Enriched<2>> enrich_crack(std::unique_ptr<Approximation<2>> base, const QuadratureScheme<2>& scheme,
                                          const CrackCells& cells, const CrackEnrichmentOptions& options,
                                          CrackEnrichmentReport& report) {
  if (options.tip != "topological" && options.tip != "geometric")
    throw InputError("tip enrichment '" + options.tip + "' is not one of: topological, geometric");
  if (options.tip == "geometric" && !(options.radius > 0.0))
    throw InputError("geometric tip enrichment needs a radius > 0");
  if (!(options.sliver >= 0.0 && options.sliver < 0.5)) throw InputError("sliver fraction must lie in [0, 0.5)");
  const Crack& crack = cells.crack();
  const Mesh<2>& mesh = cells.mesh();
  const Index n_nodal = base->n_nodal_basis();
  const auto n_tips = crack.tips().size();
  // Per nodal function: flags of the cells in its support.
  enum : unsigned { cut = 1, extension = 2 };
  std::vector<unsigned> flags(static_cast<std::size_t>(n_nodal), 0);
  std::vector<std::vector<char>> near_tip(n_tips, std::vector<char>(static_cast<std::size_t>(n_nodal), 0));
  std::vector<Index> ids;
  bool any_tip_cell = false;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    const auto kind = cells.kind(c);
    scheme.cell_support(c, *base, ids);
    for (const Index I : ids) {
      if (I >= n_nodal) continue;
      const auto Is = static_cast<std::size_t>(I);
      if (kind != CrackCells::Kind::uncut || cells.crack_on_edge(c)) flags[Is] |= cut;
      if (cells.on_extension(c)) flags[Is] |= extension;
      if (kind == CrackCells::Kind::tip) near_tip[static_cast<std::size_t>(cells.tip_of(c))][Is] = 1;
    }
    any_tip_cell = any_tip_cell || kind == CrackCells::Kind::tip;
  }
  if (n_tips > 0 && !any_tip_cell)
    throw InputError("no crack tip lies in the mesh: the crack is outside the domain (check its points)");
  for (std::size_t t = 0; t < n_tips; ++t) {
    bool found = false;
    for (Index c = 0; c < mesh.n_cells() && !found; ++c) found = cells.tip_of(c) == static_cast<int>(t);
    if (!found) {
      const Vec<2>& x = crack.tips()[t].origin;
      throw InputError("crack tip (" + std::to_string(x[0]) + ", " + std::to_string(x[1]) +
                       ") lies outside the mesh; an end outside the body must not be a tip");
    }
  }
  std::vector<EnrichmentFamily<2>> families;
  std::vector<char> tip_enriched(static_cast<std::size_t>(n_nodal), 0);
  report = {};
  for (std::size_t t = 0; t < n_tips; ++t) {
    EnrichmentFamily<2> f;
    f.functions = std::make_shared<TipBranchFunctions>(crack, static_cast<int>(t));
    for (Index I = 0; I < n_nodal; ++I) {
      const auto Is = static_cast<std::size_t>(I);
      bool take = near_tip[t][Is] || (flags[Is] & cut && flags[Is] & extension);
      if (options.tip == "geometric")
        take = take || (base->basis_node(I) - crack.tips()[t].origin).norm() <= options.radius;
      if (take) f.nodes.push_back(I), tip_enriched[Is] = 1;
    }
    report.tip_nodes += static_cast<Index>(f.nodes.size());
    families.push_back(std::move(f));
  }
  // The area of the support {φ_I ≠ 0} on either side of the crack for the Heaviside candidates
  // (the functions whose support a cut cell touches), by quadrature over the cells their supports
  // touch: a 3-point interior rule on the sub-triangles of cut cells, the method's points
  // elsewhere. For FE that is the area of the node's cells; an MLS support that a cut cell
  // touches but the crack misses gets a zero fraction.
  std::vector<std::array<double, 2>> mass(static_cast<std::size_t>(n_nodal), {0.0, 0.0});
  {
    std::vector<QuadraturePoint<2>> points;
    ShapeSet<2> shapes;
    auto accumulate = [&](const Vec<2>& x, const PointHint<2>& hint, double w, int side) {
      base->evaluate(x, hint, shapes);
      for (int i = 0; i < shapes.size(); ++i) {
        const Index I = shapes.ids[static_cast<std::size_t>(i)];
        if (I < n_nodal && flags[static_cast<std::size_t>(I)] & cut)
          if (shapes.values[static_cast<std::size_t>(i)] != 0.0)
            mass[static_cast<std::size_t>(I)][static_cast<std::size_t>(side)] += w;
      }
    };
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      scheme.cell_support(c, *base, ids);
      if (std::none_of(ids.begin(), ids.end(),
                       [&](Index I) { return I < n_nodal && flags[static_cast<std::size_t>(I)] & cut; }))
        continue;
      if (cells.kind(c) == CrackCells::Kind::uncut) {
        scheme.cell_points(c, points);
        Vec<2> centroid = Vec<2>::Zero();
        for (const auto& q : points) centroid += q.x / static_cast<double>(points.size());
        const int side = crack.side(centroid) > 0 ? 0 : 1;
        for (const auto& q : points) accumulate(q.x, q.hint, q.JxW, side);
        continue;
      }
      const auto tri = cells.triangles(c);
      const auto sides = cells.sides(c);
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
  }
  auto near_tip_any = [&](std::size_t Is) {
    for (std::size_t t = 0; t < n_tips; ++t)
      if (near_tip[t][Is] || (flags[Is] & cut && flags[Is] & extension)) return true;
    return false;
  };
  EnrichmentFamily<2> h;
  h.functions = std::make_shared<HeavisideFunction>(crack);
  for (Index I = 0; I < n_nodal; ++I) {
    const auto Is = static_cast<std::size_t>(I);
    if (!(flags[Is] & cut) || near_tip_any(Is)) continue;
    const double total = mass[Is][0] + mass[Is][1];
    if (!(std::min(mass[Is][0], mass[Is][1]) > options.sliver * total)) {
      ++report.dropped_slivers;
      continue;
    }
    h.nodes.push_back(I);
  }
  report.heaviside_nodes = static_cast<Index>(h.nodes.size());
  if (h.nodes.empty() && !splits_a_cell(cells))
    throw InputError(
        "the crack cuts no cell's interior and splits no node's support: it runs along the boundary "
        "(or outside the body), where it separates no material (a crack must run through the body)");
  report.tip_support_cells.assign(static_cast<std::size_t>(mesh.n_cells()), 0);
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    if (cells.kind(c) != CrackCells::Kind::uncut) continue;
    scheme.cell_support(c, *base, ids);
    for (const Index I : ids)
      if (I < n_nodal && tip_enriched[static_cast<std::size_t>(I)]) {
        report.tip_support_cells[static_cast<std::size_t>(c)] = 1;
        ++report.n_tip_support_cells;
        break;
      }
  }
  families.push_back(std::move(h));
  auto enriched = std::make_unique<Enriched<2>>(std::move(base), std::move(families));
  report.enriched_functions = enriched->n_basis() - enriched->n_base();
  return enriched;
}

}  // namespace xefg
