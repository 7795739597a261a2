#include "apps/cantilever/cantilever_exact.hpp"

namespace xefg::apps {

CantileverExact::CantileverExact(const CantileverGeometry& g, const IsotropicElastic& m, ElasticModel model)
    : g_(g), E_(m.youngs_modulus), nu_(m.poisson_ratio), I_(g.depth * g.depth * g.depth / 12.0) {
  if (model == ElasticModel::PlaneStrain) {
    E_ = m.youngs_modulus / (1.0 - m.poisson_ratio * m.poisson_ratio);
    nu_ = m.poisson_ratio / (1.0 - m.poisson_ratio);
  }
}

Vec<2> CantileverExact::displacement(const Vec<2>& p) const {
  const double x = p[0], y = p[1], L = g_.length, D = g_.depth, P = g_.load;
  const double c = P / (6.0 * E_ * I_);
  return {-c * y * ((6.0 * L - 3.0 * x) * x + (2.0 + nu_) * (y * y - D * D / 4.0)),
          c * (3.0 * nu_ * y * y * (L - x) + (4.0 + 5.0 * nu_) * D * D * x / 4.0 + (3.0 * L - x) * x * x)};
}

Mat<2> CantileverExact::gradient(const Vec<2>& p) const {
  const double x = p[0], y = p[1], L = g_.length, D = g_.depth, P = g_.load;
  const double c = P / (6.0 * E_ * I_);
  Mat<2> g;
  g(0, 0) = -c * y * (6.0 * L - 6.0 * x);
  g(0, 1) = -c * ((6.0 * L - 3.0 * x) * x + (2.0 + nu_) * (3.0 * y * y - D * D / 4.0));
  g(1, 0) = c * (-3.0 * nu_ * y * y + (4.0 + 5.0 * nu_) * D * D / 4.0 + 6.0 * L * x - 3.0 * x * x);
  g(1, 1) = c * 6.0 * nu_ * y * (L - x);
  return g;
}

Vec<3> CantileverExact::stress(const Vec<2>& p) const {
  const double x = p[0], y = p[1], L = g_.length, D = g_.depth, P = g_.load;
  return {-P * (L - x) * y / I_, 0.0, P / (2.0 * I_) * (D * D / 4.0 - y * y)};
}

Vec<2> CantileverExact::traction(const Vec<2>& x, const Vec<2>& n) const {
  const Vec<3> s = stress(x);
  return {s[0] * n[0] + s[2] * n[1], s[2] * n[0] + s[1] * n[1]};
}

ExactSolution<2> CantileverExact::as_exact_solution() const {
  return {[this](const Vec<2>& x) { return displacement(x); }, [this](const Vec<2>& x) { return gradient(x); }};
}

}  // namespace xefg::apps
