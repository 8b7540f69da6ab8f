#pragma once
// Expressions of named variables (x, y, ...) and named constants, compiled once and evaluated
// many times: the parser is muparser (the Debian package libmuparser-dev, the one deal.II's
// FunctionParser uses), hidden behind this header. Syntax: + - * / ^, parentheses, the
// functions sin cos tan asin acos atan sinh cosh tanh exp log (natural) log10 sqrt abs min
// max, the ternary a ? b : c, and the constant pi.
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace psm::expr {

/// A named number an expression may use (E, nu, a case's constants).
struct Constant {
  std::string name;
  double value = 0.0;
};

/// A text that is not an expression of the given variables and constants; what() is the
/// reason ("unknown variable 'z' (variables: x, y; constants: E, nu)", or the parser's message
/// with the position), without the file or key, which the caller adds.
class ExpressionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// True when `name` can name a constant or variable: a letter, then letters, digits or '_'.
bool is_identifier(const std::string& name);
/// Names an expression may not give a constant: the variables x, y, t, the material's E and
/// nu, and the parser's own constants and functions (pi, sin, ...).
const std::vector<std::string>& reserved_names();

class Expression {
public:
  /// Compiles `text` with `variables` (their values are given at each evaluation, in this
  /// order) and `constants`. Throws ExpressionError for a syntax error or an unknown name.
  Expression(const std::string& text, const std::vector<std::string>& variables,
             const std::vector<Constant>& constants);
  ~Expression();
  Expression(Expression&&) noexcept;
  Expression& operator=(Expression&&) noexcept;
  Expression(const Expression&) = delete;
  Expression& operator=(const Expression&) = delete;

  /// The value at `values` (one per variable, in the order of the constructor). Not
  /// thread-safe: one Expression per thread.
  double operator()(const std::vector<double>& values) const;
  /// Two variables (x, y).
  double operator()(double x, double y) const;
  const std::string& text() const { return text_; }
  /// True when the expression uses none of its variables (a constant such as "2 * p").
  bool is_constant() const { return constant_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string text_;
  bool constant_ = false;
};

/// The value of an expression without variables (a constant of a case), with `constants`.
double evaluate_constant(const std::string& text, const std::vector<Constant>& constants);

} // namespace psm::expr
