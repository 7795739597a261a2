#include "adaptivity/transfer/mls_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "framework/core/error.hpp"
#include "meshfree/search/cell_list.hpp"

namespace xefg {

namespace {

/// The distance from each point to its m-th nearest other point: boxes of growing half-width
/// around it in a cell list until m points lie within the half-width.
template <int dim>
std::vector<double> mth_neighbour_distance(const std::vector<Vec<dim>>& points, int m) {
  Vec<dim> lo = points.front(), hi = lo;
  for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  double volume = 1.0;
  const Vec<dim> extent = hi - lo;
  const double largest = std::max(extent.maxCoeff(), 1e-300);
  for (int k = 0; k < dim; ++k) volume *= std::max(extent[k], 1e-3 * largest);
  const double spacing = std::pow(volume / static_cast<double>(points.size()), 1.0 / dim);
  const CellList<dim> list(points, 2.0 * spacing);
  std::vector<double> out(points.size());
  std::vector<double> d2;
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (double r = 2.0 * spacing;; r *= 2.0) {
      d2.clear();
      const Vec<dim> half = Vec<dim>::Constant(r);
      list.for_each_in_box(points[i] - half, points[i] + half, [&](Index j) {
        const double s = (points[static_cast<std::size_t>(j)] - points[i]).squaredNorm();
        if (static_cast<std::size_t>(j) != i && s <= r * r) d2.push_back(s);
      });
      if (static_cast<int>(d2.size()) >= m || r > 4.0 * largest) {
        if (d2.empty()) throw Error("mls_transfer: a source point has no neighbour");
        const auto k = static_cast<std::size_t>(std::min<int>(m, static_cast<int>(d2.size())) - 1);
        std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(k), d2.end());
        out[i] = std::sqrt(d2[k]);
        break;
      }
    }
  }
  return out;
}

}  // namespace

template <int dim>
Matrix mls_transfer(const std::vector<Vec<dim>>& source, const Matrix& values, const std::vector<Vec<dim>>& target,
                    const MlsOptions& options) {
  if (values.rows() != static_cast<Index>(source.size()))
    throw Error("mls_transfer: " + std::to_string(values.rows()) + " value rows for " + std::to_string(source.size()) +
                " source points");
  if (source.size() < 2) throw Error("mls_transfer: at least two source points are needed");
  // The basis size: 1 + dim (linear) or (dim + 1)(dim + 2) / 2 (quadratic).
  const int m = options.basis_order == 1 ? dim + 1 : (dim + 1) * (dim + 2) / 2;
  const std::vector<double> distance = mth_neighbour_distance(source, m);
  std::vector<Vec<dim>> radii(source.size());
  for (std::size_t i = 0; i < source.size(); ++i) radii[i] = Vec<dim>::Constant(options.dilation * distance[i]);
  const Mls<dim> mls(source, std::move(radii), options);
  Matrix out = Matrix::Zero(static_cast<Index>(target.size()), values.cols());
  ShapeSet<dim> shapes;
  for (std::size_t t = 0; t < target.size(); ++t) {
    mls.evaluate(target[t], PointHint<dim>{}, shapes);
    for (int a = 0; a < shapes.size(); ++a)
      out.row(static_cast<Index>(t)) +=
          shapes.values[static_cast<std::size_t>(a)] * values.row(shapes.ids[static_cast<std::size_t>(a)]);
  }
  return out;
}

template Matrix mls_transfer<2>(const std::vector<Vec<2>>&, const Matrix&, const std::vector<Vec<2>>&,
                                const MlsOptions&);
template Matrix mls_transfer<3>(const std::vector<Vec<3>>&, const Matrix&, const std::vector<Vec<3>>&,
                                const MlsOptions&);

}  // namespace xefg
