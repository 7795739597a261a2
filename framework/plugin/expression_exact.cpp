#include "framework/plugin/expression_exact.hpp"

#include "framework/io/scene_expressions.hpp"

namespace xefg {

namespace {

template <int dim>
ExactSolution<dim> expression_exact(const Parameters& e) {
  ExactSolution<dim> exact;
  const auto u = vector_expression<dim>(e, "displacement");
  exact.displacement = [u](const Vec<dim>& x) { return u.at(x); };
  if (e.has("gradient")) {
    std::vector<VectorExpression<dim>> rows;
    for (int i = 0; i < dim; ++i)
      rows.push_back(vector_expression<dim>(e, "gradient", static_cast<std::size_t>(i * dim), dim * dim));
    exact.gradient = [rows](const Vec<dim>& x) {
      Mat<dim> g;
      for (int i = 0; i < dim; ++i) g.row(i) = rows[static_cast<std::size_t>(i)].at(x).transpose();
      return g;
    };
  } else {
    exact.gradient = [u](const Vec<dim>& x) {
      Mat<dim> g;
      const double h = 1e-3 * (1.0 + x.norm());
      for (int j = 0; j < dim; ++j) {
        const Vec<dim> e = Vec<dim>::Unit(j) * h;
        g.col(j) = (u.at(x - 2 * e) - 8.0 * u.at(x - e) + 8.0 * u.at(x + e) - u.at(x + 2 * e)) / (12.0 * h);
      }
      return g;
    };
  }
  return exact;
}

}  // namespace

void register_expression_exact(Registries& r) {
  Schema s("exact solution as expressions of x, y, z");
  s.required_string_list("displacement", "exact u components (expressions)").length_range(2, 3).expression();
  s.optional_string_list("gradient",
                         "exact du_i/dx_j, row-major (dim*dim expressions); absent: 4th-order central differences")
      .length_range(4, 9)
      .expression();
  r.exact_solutions.add(
      "expression", "u (and optionally its gradient) as expressions, interpreted per point", std::move(s),
      ExactSolutionFactory{
          [](const Parameters& p, const IsotropicElastic&, ElasticModel) { return expression_exact<2>(p); },
          [](const Parameters& p, const IsotropicElastic&, ElasticModel) { return expression_exact<3>(p); }});
}

}  // namespace xefg
