// The MLS transfer of point data (adaptivity/transfer): the patch test — a linear field given at
// scattered source points arrives exactly (1e-12) at other scattered target points, a quadratic
// one too with a quadratic basis, in 2D and 3D — and a smooth field's transfer error falls with
// the source spacing at second order for the linear basis. Oracles: the fields themselves.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "adaptivity/transfer/mls_transfer.hpp"
#include "framework/core/error.hpp"

namespace xefg {
namespace {

template <int dim>
std::vector<Vec<dim>> scattered(int per_direction, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  const double h = 1.0 / (per_direction - 1);
  std::vector<Vec<dim>> points;
  const int total = static_cast<int>(std::pow(per_direction, dim));
  for (int k = 0; k < total; ++k) {
    Vec<dim> x;
    int rest = k;
    for (int d = 0; d < dim; ++d, rest /= per_direction) {
      const int i = rest % per_direction;
      const bool edge = i == 0 || i == per_direction - 1;
      x[d] = i * h + (edge ? 0.0 : jitter(rng) * h);
    }
    points.push_back(x);
  }
  return points;
}

template <int dim, class F>
Matrix sample(const std::vector<Vec<dim>>& points, F f) {
  Matrix v(static_cast<Index>(points.size()), 2);
  for (std::size_t i = 0; i < points.size(); ++i) v.row(static_cast<Index>(i)) = f(points[i]).transpose();
  return v;
}

/// The largest error of the transferred patch field (linear, or quadratic with order 2).
template <int dim>
double patch_error(int order) {
  const auto source = scattered<dim>(dim == 2 ? 12 : 6, 1), target = scattered<dim>(dim == 2 ? 9 : 5, 2);
  const auto field = [order](const Vec<dim>& x) {
    double a = 0.5 + x.sum(), b = 1.0 - 2.0 * x[0] + 0.3 * x[dim - 1];
    if (order == 2) a += x[0] * x[dim - 1] - 0.7 * x[1] * x[1], b += 2.0 * x[0] * x[0];
    return Vec<2>(a, b);
  };
  MlsOptions o;
  o.basis_order = order;
  o.dilation = order == 1 ? 2.0 : 2.5;
  const Matrix moved = mls_transfer<dim>(source, sample(source, field), target, o);
  return (moved - sample(target, field)).cwiseAbs().maxCoeff();
}

TEST(MlsTransfer, ReproducesLinearFieldsExactlyIn2DAnd3D) {
  EXPECT_LT(patch_error<2>(1), 1e-11);
  EXPECT_LT(patch_error<3>(1), 1e-11);
}

TEST(MlsTransfer, ReproducesQuadraticFieldsWithAQuadraticBasis) {
  EXPECT_LT(patch_error<2>(2), 1e-11);
  EXPECT_LT(patch_error<3>(2), 1e-11);
}

TEST(MlsTransfer, SmoothFieldErrorFallsAtSecondOrderWithTheLinearBasis) {
  const auto field = [](const Vec<2>& x) {
    return Vec<2>(std::sin(3 * x[0]) * std::cos(2 * x[1]), std::exp(x[0] * x[1]));
  };
  const auto target = scattered<2>(7, 5);
  const auto error = [&](int n) {
    const auto source = scattered<2>(n, 3);
    return (mls_transfer<2>(source, sample(source, field), target) - sample(target, field)).cwiseAbs().maxCoeff();
  };
  const double coarse = error(11), fine = error(21);
  const double rate = std::log(coarse / fine) / std::log(2.0);
  EXPECT_GT(rate, 1.6) << coarse << " -> " << fine;
}

TEST(MlsTransfer, RefusesMismatchedValues) {
  const auto source = scattered<2>(4, 1);
  EXPECT_THROW(mls_transfer<2>(source, Matrix::Zero(3, 1), source), Error);
}

}  // namespace
}  // namespace xefg
