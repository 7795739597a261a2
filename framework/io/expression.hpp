// A scalar expression of the coordinates x, y, z (scene values that vary in space: imposed
// displacements, tractions, pressures, exact solutions), parsed by muParser once and then
// evaluated per point. Invariants: a constructed Expression has parsed and evaluated once at
// the origin (so syntax errors and unknown names surface as InputError at load time), every
// value it returns is finite (else InputError at the point), and evaluation is thread-safe
// (each thread evaluates its own compiled copy). muParser stays inside expression.cpp.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "framework/core/types.hpp"

namespace xefg {

class Expression {
 public:
  /// Parses `source` in the variables x, y, z and the constant pi (muParser's functions:
  /// sin, cos, tan, asin, acos, atan, atan2, sinh, cosh, tanh, exp, log, ln, log10, sqrt, abs,
  /// sign, min, max, sum, avg, rint, and the operators + - * / ^ ?: < > <= >= == != && ||).
  /// `where` locates it in a scene ("bracket.toml:12:9: key 'displacement[0].value[1]'");
  /// a bad expression throws InputError "<where>: <reason> at position p ('token') in '...'".
  Expression(std::string source, std::string where);
  /// A constant (no parsing).
  explicit Expression(double value);

  /// The value at the point (missing coordinates are 0); thread-safe. A non-finite value
  /// (1/(x - 0.01) at x = 0.01) is an InputError naming `where`, the expression and the point.
  [[nodiscard]] double operator()(const std::array<double, 3>& x) const;
  template <int dim>
  [[nodiscard]] double at(const Vec<dim>& x) const {
    std::array<double, 3> p{0.0, 0.0, 0.0};
    for (int k = 0; k < dim; ++k) p[static_cast<std::size_t>(k)] = x[k];
    return (*this)(p);
  }
  [[nodiscard]] const std::string& source() const { return source_; }
  /// No variable occurs in it: its value is constant_value().
  [[nodiscard]] bool is_constant() const { return constant_; }
  [[nodiscard]] double constant_value() const { return value_; }
  /// The variables it uses, sorted ("x", "y").
  [[nodiscard]] const std::vector<std::string>& variables() const { return variables_; }

 private:
  [[noreturn]] void throw_not_finite(const std::array<double, 3>& x, double value) const;

  std::string source_;
  std::string where_;
  bool constant_ = true;
  double value_ = 0.0;
  std::uint64_t id_ = 0;  ///< key of the per-thread compiled copies
  std::vector<std::string> variables_;
};

/// A vector of expressions, one per component (a displacement, a traction).
template <int dim>
struct VectorExpression {
  std::vector<Expression> components;  ///< size dim
  [[nodiscard]] Vec<dim> at(const Vec<dim>& x) const {
    Vec<dim> v;
    for (int k = 0; k < dim; ++k) v[k] = components[static_cast<std::size_t>(k)].at<dim>(x);
    return v;
  }
};

}  // namespace xefg
