// Expressions read from a scene's keys: each keeps the file:line of its key, so a bad
// expression (or one evaluated to a non-finite value) is reported where it was written.
#pragma once

#include <string>

#include "framework/io/expression.hpp"
#include "framework/io/parameters.hpp"

namespace xefg {

/// The expression of a string key.
Expression expression_of(const Parameters& p, const std::string& key);

/// dim expressions from a string-list key, entries [offset, offset + dim) of a list of n.
template <int dim>
VectorExpression<dim> vector_expression(const Parameters& p, const std::string& key, std::size_t offset = 0,
                                        std::size_t n = dim);

extern template VectorExpression<2> vector_expression<2>(const Parameters&, const std::string&, std::size_t,
                                                         std::size_t);
extern template VectorExpression<3> vector_expression<3>(const Parameters&, const std::string&, std::size_t,
                                                         std::size_t);

}  // namespace xefg
