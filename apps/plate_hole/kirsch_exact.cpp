#include "apps/plate_hole/kirsch_exact.hpp"

#include <cmath>

namespace xefg::apps {

KirschExact::KirschExact(double radius, double remote_stress, const IsotropicElastic& m, ElasticModel model)
    : a_(radius),
      s0_(remote_stress),
      mu_(m.shear_modulus()),
      kappa_(model == ElasticModel::PlaneStrain ? 3.0 - 4.0 * m.poisson_ratio
                                                : (3.0 - m.poisson_ratio) / (1.0 + m.poisson_ratio)),
      compliance_(m.stiffness(model).inverse()) {}

Vec<2> KirschExact::displacement(const Vec<2>& x) const {
  const double r = x.norm(), t = std::atan2(x[1], x[0]), a = a_, k = kappa_;
  const double c = s0_ * a / (8.0 * mu_);
  return {c * ((r / a) * (k + 1.0) * std::cos(t) + (2.0 * a / r) * ((1.0 + k) * std::cos(t) + std::cos(3 * t)) -
               (2.0 * a * a * a / (r * r * r)) * std::cos(3 * t)),
          c * ((r / a) * (k - 3.0) * std::sin(t) + (2.0 * a / r) * ((1.0 - k) * std::sin(t) + std::sin(3 * t)) -
               (2.0 * a * a * a / (r * r * r)) * std::sin(3 * t))};
}

Vec<3> KirschExact::stress(const Vec<2>& x) const {
  const double r = x.norm(), t = std::atan2(x[1], x[0]);
  const double a2 = a_ * a_ / (r * r), a4 = a2 * a2;
  return {s0_ * (1.0 - a2 * (1.5 * std::cos(2 * t) + std::cos(4 * t)) + 1.5 * a4 * std::cos(4 * t)),
          s0_ * (-a2 * (0.5 * std::cos(2 * t) - std::cos(4 * t)) - 1.5 * a4 * std::cos(4 * t)),
          s0_ * (-a2 * (0.5 * std::sin(2 * t) + std::sin(4 * t)) + 1.5 * a4 * std::sin(4 * t))};
}

Vec<2> KirschExact::traction(const Vec<2>& x, const Vec<2>& n) const {
  const Vec<3> s = stress(x);
  return {s[0] * n[0] + s[2] * n[1], s[2] * n[0] + s[1] * n[1]};
}

ExactSolution<2> KirschExact::as_exact_solution() const {
  return {[this](const Vec<2>& x) { return displacement(x); },
          [this](const Vec<2>& x) {
            const VoigtVector e = compliance_ * VoigtVector(stress(x));
            Mat<2> g;
            g << e[0], 0.5 * e[2], 0.5 * e[2], e[1];
            return g;
          }};
}

}  // namespace xefg::apps
