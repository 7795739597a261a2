#include "apps/l_shape/l_shape_exact.hpp"

#include <cmath>
#include <numbers>

namespace xefg::apps {

namespace {
constexpr double omega = 1.5 * std::numbers::pi;  // interior angle of the re-entrant corner
constexpr double phi0 = 0.75 * std::numbers::pi;  // the bisector's angle
}  // namespace

double LShapeExact::exponent() {
  // Newton on f(λ) = sin(λω) + λ sin ω = sin(3πλ/2) − λ from λ = 0.5.
  double l = 0.5;
  for (int k = 0; k < 50; ++k) {
    const double f = std::sin(l * omega) + l * std::sin(omega), df = omega * std::cos(l * omega) + std::sin(omega);
    const double step = f / df;
    l -= step;
    if (std::abs(step) < 1e-16) break;
  }
  return l;
}

LShapeExact::LShapeExact(double amplitude, const IsotropicElastic& m, ElasticModel model)
    : a_(amplitude),
      mu_(m.shear_modulus()),
      kappa_(model == ElasticModel::PlaneStrain ? 3.0 - 4.0 * m.poisson_ratio
                                                : (3.0 - m.poisson_ratio) / (1.0 + m.poisson_ratio)),
      lambda_(exponent()),
      q_(-std::cos((lambda_ - 1.0) * omega / 2.0) / std::cos((lambda_ + 1.0) * omega / 2.0)),
      compliance_(m.stiffness(model).inverse()) {}

Vec<2> LShapeExact::displacement(const Vec<2>& x) const {
  const double c = std::cos(phi0), s = std::sin(phi0);
  const double xr = c * x[0] + s * x[1], yr = -s * x[0] + c * x[1];
  const double r = x.norm(), t = std::atan2(yr, xr), l = lambda_, q = q_, k = kappa_;
  const double scale = a_ / (2.0 * mu_) * std::pow(r, l);
  const double ux = scale * ((k - q * (l + 1.0)) * std::cos(l * t) - l * std::cos((l - 2.0) * t));
  const double uy = scale * ((k + q * (l + 1.0)) * std::sin(l * t) + l * std::sin((l - 2.0) * t));
  return {c * ux - s * uy, s * ux + c * uy};
}

Vec<3> LShapeExact::stress(const Vec<2>& x) const {
  const double c = std::cos(phi0), s = std::sin(phi0);
  const double xr = c * x[0] + s * x[1], yr = -s * x[0] + c * x[1];
  const double r = x.norm(), t = std::atan2(yr, xr), l = lambda_, q = q_;
  const double scale = a_ * l * std::pow(r, l - 1.0);
  const double sxx = scale * ((2.0 - q * (l + 1.0)) * std::cos((l - 1.0) * t) - (l - 1.0) * std::cos((l - 3.0) * t));
  const double syy = scale * ((2.0 + q * (l + 1.0)) * std::cos((l - 1.0) * t) + (l - 1.0) * std::cos((l - 3.0) * t));
  const double sxy = scale * ((l - 1.0) * std::sin((l - 3.0) * t) + q * (l + 1.0) * std::sin((l - 1.0) * t));
  return {c * c * sxx - 2.0 * c * s * sxy + s * s * syy, s * s * sxx + 2.0 * c * s * sxy + c * c * syy,
          c * s * (sxx - syy) + (c * c - s * s) * sxy};
}

Vec<2> LShapeExact::traction(const Vec<2>& x, const Vec<2>& n) const {
  const Vec<3> s = stress(x);
  return {s[0] * n[0] + s[2] * n[1], s[2] * n[0] + s[1] * n[1]};
}

ExactSolution<2> LShapeExact::as_exact_solution() const {
  return {[*this](const Vec<2>& x) { return displacement(x); },
          [*this](const Vec<2>& x) {
            const VoigtVector e = compliance_ * VoigtVector(stress(x));
            Mat<2> g;
            g << e[0], 0.5 * e[2], 0.5 * e[2], e[1];
            return g;
          },
          {Vec<2>::Zero()}};  // the re-entrant corner
}

}  // namespace xefg::apps
