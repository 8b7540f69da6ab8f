// The muparser wrapper: variables bound to storage of the Expression, constants defined by
// value, unknown names caught by a variable factory (so the message names them), syntax
// checked when the expression is compiled rather than at its first evaluation.
#include "common/expr/expression.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <muParser.h>

namespace psm::expr {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

/// muparser calls this for a name that is neither a variable nor a constant nor a function:
/// it is recorded (for the message) and bound to a dummy value.
double* collect_unknown(const char* name, void* user) {
  auto* unknown = static_cast<std::vector<std::string>*>(user);
  unknown->emplace_back(name);
  static double dummy = 0.0;
  return &dummy;
}

} // namespace

bool is_identifier(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

const std::vector<std::string>& reserved_names() {
  static const std::vector<std::string> names = {
      "x",    "y",    "t",    "E",    "nu",    "pi",    "sin",   "cos", "tan",  "asin",  "acos",
      "atan", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh", "log", "log2", "log10", "ln",
      "exp",  "sqrt", "sign", "rint", "abs",   "min",   "max",   "sum", "avg"};
  return names;
}

struct Expression::Impl {
  mu::Parser parser;
  std::vector<double> values; ///< the variables' storage, bound by address
};

Expression::Expression(const std::string& text, const std::vector<std::string>& variables,
                       const std::vector<Constant>& constants)
    : impl_(std::make_unique<Impl>()), text_(text) {
  std::vector<std::string> names;
  for (const Constant& c : constants)
    names.push_back(c.name);
  const std::string context =
      " (variables: " + join(variables) + "; constants: " + join(names) + ", pi)";
  std::vector<std::string> unknown;
  try {
    mu::Parser& p = impl_->parser;
    impl_->values.assign(variables.size(), 0.0);
    for (std::size_t i = 0; i < variables.size(); ++i)
      p.DefineVar(variables[i], &impl_->values[i]);
    p.DefineConst("pi", M_PI);
    for (const Constant& c : constants)
      p.DefineConst(c.name, c.value);
    p.SetVarFactory(collect_unknown, &unknown);
    p.SetExpr(text);
    // Parses the whole expression now: syntax errors and unknown names.
    constant_ = p.GetUsedVar().empty();
  } catch (const mu::Parser::exception_type& e) {
    // "sinn(x)": the parser stops at the parenthesis; the unknown name is the better message.
    const std::string name = unknown.empty() ? "" : "unknown name '" + unknown.front() + "'; ";
    throw ExpressionError(name + e.GetMsg() + context);
  }
  if (!unknown.empty()) throw ExpressionError("unknown name '" + unknown.front() + "'" + context);
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw ExpressionError("empty expression" + context);
}

Expression::~Expression() = default;
Expression::Expression(Expression&&) noexcept = default;
Expression& Expression::operator=(Expression&&) noexcept = default;

double Expression::operator()(const std::vector<double>& values) const {
  if (values.size() != impl_->values.size())
    throw std::logic_error("expression '" + text_ + "': " + std::to_string(values.size()) +
                           " values for " + std::to_string(impl_->values.size()) + " variables");
  std::copy(values.begin(), values.end(), impl_->values.begin());
  try {
    return impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw ExpressionError(e.GetMsg());
  }
}

double Expression::operator()(double x, double y) const {
  if (impl_->values.size() != 2)
    throw std::logic_error("expression '" + text_ + "': evaluated at (x, y) but has " +
                           std::to_string(impl_->values.size()) + " variables");
  impl_->values[0] = x;
  impl_->values[1] = y;
  try {
    return impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw ExpressionError(e.GetMsg());
  }
}

double evaluate_constant(const std::string& text, const std::vector<Constant>& constants) {
  return Expression(text, {}, constants)(std::vector<double>{});
}

} // namespace psm::expr
