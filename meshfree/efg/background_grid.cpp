#include "meshfree/efg/background_grid.hpp"

#include <cmath>

#include "framework/core/error.hpp"

namespace xefg {
namespace {

// Clips a convex polygon to the axis-aligned box [lo, hi].
void clip_to_box(std::vector<Vec<2>>& poly, const Vec<2>& lo, const Vec<2>& hi, std::vector<Vec<2>>& scratch) {
  for (int side = 0; side < 4 && !poly.empty(); ++side) {
    const int k = side / 2;
    const double bound = side % 2 == 0 ? lo[k] : hi[k];
    const double sign = side % 2 == 0 ? -1.0 : 1.0;  // keep sign·(x_k − bound) ≤ 0
    scratch.clear();
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec<2>& a = poly[i];
      const Vec<2>& b = poly[(i + 1) % poly.size()];
      const double fa = sign * (a[k] - bound), fb = sign * (b[k] - bound);
      if (fa <= 0.0) scratch.push_back(a);
      if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) scratch.push_back(a + (fa / (fa - fb)) * (b - a));
    }
    poly.swap(scratch);
  }
}

}  // namespace

BackgroundGridIntegration::BackgroundGridIntegration(const Mesh<2>& domain, double cell_size, int degree) {
  if (!(cell_size > 0.0)) throw InputError("background grid: cell size must be > 0");
  Vec<2> lo = domain.nodes.front(), hi = lo;
  for (const auto& p : domain.nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const int nx = std::max(1, static_cast<int>(std::ceil((hi[0] - lo[0]) / cell_size - 1e-9)));
  const int ny = std::max(1, static_cast<int>(std::ceil((hi[1] - lo[1]) / cell_size - 1e-9)));
  if (static_cast<double>(nx) * ny > 2e7) throw InputError("background grid: too many cells for this cell size");
  const ReferenceRule rule = reference_rule(CellType::T3, degree);
  std::vector<std::vector<std::pair<Vec<2>, double>>> per_cell(static_cast<std::size_t>(nx) *
                                                               static_cast<std::size_t>(ny));
  std::vector<Vec<2>> poly, scratch;
  const int nv = cell_info(domain.cell_type).n_vertices;
  for (Index c = 0; c < domain.n_cells(); ++c) {
    const auto nodes = domain.cell_nodes(c);
    Vec<2> clo = domain.nodes[static_cast<std::size_t>(nodes[0])], chi = clo;
    for (int v = 0; v < nv; ++v) {
      const Vec<2>& p = domain.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(v)])];
      clo = clo.cwiseMin(p), chi = chi.cwiseMax(p);
    }
    const int i0 = std::clamp(static_cast<int>(std::floor((clo[0] - lo[0]) / cell_size)), 0, nx - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((chi[0] - lo[0]) / cell_size)), 0, nx - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor((clo[1] - lo[1]) / cell_size)), 0, ny - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((chi[1] - lo[1]) / cell_size)), 0, ny - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        poly.clear();
        for (int v = 0; v < nv; ++v)
          poly.push_back(domain.nodes[static_cast<std::size_t>(nodes[static_cast<std::size_t>(v)])]);
        const Vec<2> blo = lo + cell_size * Vec<2>(i, j);
        clip_to_box(poly, blo, blo + Vec<2>::Constant(cell_size), scratch);
        if (poly.size() < 3) continue;
        auto& pts = per_cell[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)];
        for (std::size_t t = 1; t + 1 < poly.size(); ++t) {
          const Vec<2>& a = poly[0];
          const Vec<2> e1 = poly[t] - a, e2 = poly[t + 1] - a;
          const double twice_area = e1[0] * e2[1] - e1[1] * e2[0];
          if (!(twice_area > 0.0)) continue;
          for (int q = 0; q < rule.n_points(); ++q)
            pts.emplace_back(a + rule.point(q)[0] * e1 + rule.point(q)[1] * e2,
                             rule.weights[static_cast<std::size_t>(q)] * twice_area);
        }
      }
  }
  offsets_.push_back(0);
  for (const auto& pts : per_cell) {
    if (pts.empty()) {
      ++n_culled_;
      continue;
    }
    double area = 0.0;
    for (const auto& [x, w] : pts) {
      x_.push_back(x);
      w_.push_back(w);
      area += w;
    }
    if (area < cell_size * cell_size * (1.0 - 1e-9)) ++n_cut_;
    offsets_.push_back(static_cast<Index>(x_.size()));
  }
}

void BackgroundGridIntegration::cell_points(Index c, std::vector<QuadraturePoint<2>>& out) const {
  const Index b = offsets_[static_cast<std::size_t>(c)], e = offsets_[static_cast<std::size_t>(c) + 1];
  out.resize(static_cast<std::size_t>(e - b));
  for (Index k = b; k < e; ++k) {
    QuadraturePoint<2>& p = out[static_cast<std::size_t>(k - b)];
    p = QuadraturePoint<2>{};
    p.x = x_[static_cast<std::size_t>(k)];
    p.JxW = w_[static_cast<std::size_t>(k)];
  }
}

double BackgroundGridIntegration::total_weight() const {
  double s = 0.0;
  for (const double w : w_) s += w;
  return s;
}

}  // namespace xefg
