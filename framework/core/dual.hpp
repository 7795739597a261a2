// Forward-mode automatic differentiation: a dual number carries a value and its derivatives
// with respect to N inputs (Griewank & Walther 2008, ch. 3), so a stress update written once
// in Dual arithmetic yields its exact (consistent) tangent. Fixed size, no allocation; usable
// as an Eigen scalar (NumTraits below). Branches compare values only.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace xefg {

template <int N>
struct Dual {
  using Gradient = Eigen::Matrix<double, N, 1>;
  double v = 0.0;
  Gradient d = Gradient::Zero();

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT(google-explicit-constructor): constants mix freely
  Dual(double value, const Gradient& derivative) : v(value), d(derivative) {}
  /// The i-th input with value x (derivative e_i).
  static Dual variable(double x, int i) {
    Dual r(x);
    r.d[i] = 1.0;
    return r;
  }

  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = d * o.v + o.d * v;
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const double inv = 1.0 / o.v;
    d = (d - o.d * (v * inv)) * inv;
    v *= inv;
    return *this;
  }
  Dual operator-() const { return {-v, -d}; }
};

template <int N>
Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
Dual<N> operator+(Dual<N> a, double b) {
  a.v += b;
  return a;
}
template <int N>
Dual<N> operator+(double b, Dual<N> a) {
  a.v += b;
  return a;
}
template <int N>
Dual<N> operator-(Dual<N> a, double b) {
  a.v -= b;
  return a;
}
template <int N>
Dual<N> operator-(double b, const Dual<N>& a) {
  return {b - a.v, -a.d};
}
template <int N>
Dual<N> operator*(Dual<N> a, double b) {
  a.v *= b;
  a.d *= b;
  return a;
}
template <int N>
Dual<N> operator*(double b, Dual<N> a) {
  return a * b;
}
template <int N>
Dual<N> operator/(Dual<N> a, double b) {
  return a * (1.0 / b);
}
template <int N>
Dual<N> operator/(double b, const Dual<N>& a) {
  const double inv = 1.0 / a.v;
  return {b * inv, a.d * (-b * inv * inv)};
}
template <int N>
bool operator<(const Dual<N>& a, const Dual<N>& b) {
  return a.v < b.v;
}
template <int N>
bool operator>(const Dual<N>& a, const Dual<N>& b) {
  return a.v > b.v;
}
template <int N>
Dual<N> sqrt(const Dual<N>& a) {
  const double s = std::sqrt(a.v);
  return {s, a.d * (0.5 / s)};
}
template <int N>
Dual<N> log(const Dual<N>& a) {
  return {std::log(a.v), a.d / a.v};
}
template <int N>
Dual<N> cbrt(const Dual<N>& a) {
  const double c = std::cbrt(a.v);
  return {c, a.d * (c / (3.0 * a.v))};
}
template <int N>
Dual<N> abs(const Dual<N>& a) {
  return a.v < 0.0 ? -a : a;
}

/// The value of a plain number or a dual (generic code reads values through this).
inline double value_of(double x) {
  return x;
}
template <int N>
double value_of(const Dual<N>& x) {
  return x.v;
}

}  // namespace xefg

template <int N>
struct Eigen::NumTraits<xefg::Dual<N>> : Eigen::NumTraits<double> {
  using Real = xefg::Dual<N>;
  using NonInteger = xefg::Dual<N>;
  using Nested = xefg::Dual<N>;
  using Literal = xefg::Dual<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 1 + 2 * N
  };
};
