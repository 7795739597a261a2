#include "framework/io/scene_expressions.hpp"

namespace xefg {

Expression expression_of(const Parameters& p, const std::string& key) {
  return {p.get_string(key), p.where(key) + ": key '" + p.key_path(key) + "'"};
}

template <int dim>
VectorExpression<dim> vector_expression(const Parameters& p, const std::string& key, std::size_t offset,
                                        std::size_t n) {
  const auto& v = p.get_string_list(key);
  if (v.size() != n) p.fail(key, "needs " + std::to_string(n) + " entries for this " + std::to_string(dim) + "D model");
  VectorExpression<dim> e;
  for (int k = 0; k < dim; ++k) {
    const std::size_t i = offset + static_cast<std::size_t>(k);
    e.components.emplace_back(v[i], p.where(key) + ": key '" + p.key_path(key) + "[" + std::to_string(i) + "]'");
  }
  return e;
}

template VectorExpression<2> vector_expression<2>(const Parameters&, const std::string&, std::size_t, std::size_t);
template VectorExpression<3> vector_expression<3>(const Parameters&, const std::string&, std::size_t, std::size_t);

}  // namespace xefg
