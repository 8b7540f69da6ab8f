#pragma once
// Expressions in a case: the named constants, tractions, pressures, body forces and prescribed
// displacements given as expressions of x, y, and the exact solution (`exact:`). The loader
// compiles each once (a bad one is a CaseError naming the file, the key, the expression and the
// parser's message); the scene compiles them again where it evaluates them.
#include "common/cases/case_spec.h"
#include "common/expr/expression.h"

#include <optional>
#include <string>
#include <vector>

namespace psm::cases {

/// The constants an expression of the case may use: E and nu of the material, then the case's
/// `constants` in order.
std::vector<expr::Constant> expression_constants(const CaseSpec& spec);

/// Compiles an expression of x, y of the case. Throws CaseError naming `key`.
expr::Expression compile_xy(const CaseSpec& spec, const std::string& text, const std::string& key);

/// A scalar of the case given as a number or as an expression of x, y (an expression that uses
/// neither is evaluated once: a constant, exactly as if given as its number).
class SpatialValue {
public:
  /// `expression` empty: the constant `value`.
  SpatialValue(const CaseSpec& spec, double value, const std::string& expression,
               const std::string& key);
  double operator()(double x, double y) const {
    return expression_ ? (*expression_)(x, y) : value_;
  }
  bool is_constant() const { return !expression_; }

private:
  double value_ = 0.0;
  std::optional<expr::Expression> expression_;
};

} // namespace psm::cases
