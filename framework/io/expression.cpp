#include "framework/io/expression.hpp"

#include <atomic>
#include <cmath>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include <muParser.h>

#include "framework/core/error.hpp"

namespace xefg {
namespace {

// One thread's parsed copy: muParser binds variables by address and keeps its evaluation stack
// in the parser, so a parser serves one thread at a time.
struct Compiled {
  mu::Parser parser;
  std::array<double, 3> x{0.0, 0.0, 0.0};
  explicit Compiled(const std::string& source) {
    parser.DefineVar("x", &x[0]);
    parser.DefineVar("y", &x[1]);
    parser.DefineVar("z", &x[2]);
    parser.DefineConst("pi", std::numbers::pi);
    parser.SetExpr(source);
  }
};

std::atomic<std::uint64_t> next_id{1};

Compiled& compiled_for_this_thread(std::uint64_t id, const std::string& source) {
  thread_local std::unordered_map<std::uint64_t, std::unique_ptr<Compiled>> cache;
  // A few recently used expressions first (a vector expression evaluates its components in
  // turn at every point): a linear scan of 8 ids is cheaper than the hash look-up.
  constexpr std::size_t n_recent = 8;
  thread_local std::array<std::pair<std::uint64_t, Compiled*>, n_recent> recent{};
  thread_local std::size_t next = 0;
  for (const auto& [key, compiled] : recent)
    if (key == id) return *compiled;
  auto& slot = cache[id];
  if (!slot) slot = std::make_unique<Compiled>(source);
  recent[next] = {id, slot.get()};
  next = (next + 1) % n_recent;
  return *slot;
}

std::string shorten(const std::string& s) {
  constexpr std::size_t max_shown = 200;
  return s.size() <= max_shown ? s : s.substr(0, max_shown) + "... (" + std::to_string(s.size()) + " characters)";
}

}  // namespace

Expression::Expression(double value) : source_(std::to_string(value)), value_(value) {}

Expression::Expression(std::string source, std::string where) : source_(std::move(source)), where_(std::move(where)) {
  const std::string prefix = where_.empty() ? std::string() : where_ + ": ";
  if (source_.find_first_not_of(" \t") == std::string::npos)
    throw InputError(prefix + "empty expression; give a number or an expression of x, y, z");
  try {
    Compiled c(source_);
    value_ = c.parser.Eval();  // parses; a syntax error or an unknown name throws here
    for (const auto& [name, ptr] : c.parser.GetUsedVar()) variables_.push_back(name);
  } catch (const mu::Parser::exception_type& e) {
    const std::string token = e.GetToken();
    std::string message = prefix + "bad expression '" + shorten(source_) + "': " + e.GetMsg();
    // muParser's messages already name the position; add the token when it has one.
    if (!token.empty() && message.find('"' + token + '"') == std::string::npos &&
        message.find('\'' + token + '\'') == std::string::npos)
      message += " (token '" + shorten(token) + "')";
    message += ". Variables: x, y, z; constant: pi; e.g. '1e-3 * x + 2 * y^2'";
    throw InputError(message);
  }
  constant_ = variables_.empty();
  if (constant_ && !std::isfinite(value_))
    throw InputError(prefix + "expression '" + shorten(source_) + "' is not finite (" + std::to_string(value_) + ")");
  if (!constant_) id_ = next_id.fetch_add(1);
}

double Expression::operator()(const std::array<double, 3>& x) const {
  if (constant_) return value_;
  Compiled& c = compiled_for_this_thread(id_, source_);
  c.x = x;
  const double value = c.parser.Eval();
  if (!std::isfinite(value)) throw_not_finite(x, value);
  return value;
}

void Expression::throw_not_finite(const std::array<double, 3>& x, double value) const {
  std::ostringstream message;
  message.precision(12);
  message << (where_.empty() ? std::string() : where_ + ": ") << "expression '" << shorten(source_)
          << "' is not finite (" << value << ") at (x, y, z) = (" << x[0] << ", " << x[1] << ", " << x[2]
          << "); give an expression that is finite wherever the run evaluates it";
  throw InputError(message.str());
}

}  // namespace xefg
