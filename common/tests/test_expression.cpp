// The expression evaluator (muparser behind common/expr): values, constants, and the errors a
// case author meets, each naming what is wrong.
#include "common/expr/expression.h"

#include <cmath>

#include <gtest/gtest.h>

namespace psm::expr {
namespace {

const std::vector<Constant> kConstants = {{"E", 38e9}, {"nu", 0.23}, {"P", 1e4}};

std::string error_of(const std::string& text,
                     const std::vector<std::string>& variables = {"x", "y"}) {
  try {
    Expression e(text, variables, kConstants);
  } catch (const ExpressionError& e) {
    return e.what();
  }
  return "";
}

// Requirement: an expression shall evaluate with its variables and constants, with the usual
// precedence (^ before unary minus, right-associative).
TEST(Expression, EvaluatesWithVariablesAndConstants) {
  const Expression e("P * x^2 - y / E + sin(pi * x)", {"x", "y"}, kConstants);
  EXPECT_DOUBLE_EQ(e(0.5, 38e9), 1e4 * 0.25 - 1.0 + 1.0);
  EXPECT_DOUBLE_EQ(Expression("-x^2", {"x", "y"}, {})(3.0, 0.0), -9.0);
  EXPECT_DOUBLE_EQ(Expression("2^3^2", {}, {})(std::vector<double>{}), 512.0);
  EXPECT_DOUBLE_EQ(Expression("x > 0 ? sqrt(x) : -1", {"x", "y"}, {})(4.0, 0.0), 2.0);
  EXPECT_DOUBLE_EQ(Expression("log(exp(2)) + log10(1000)", {}, {})(std::vector<double>{}), 5.0);
  EXPECT_DOUBLE_EQ(evaluate_constant("E / (1 - nu^2)", kConstants), 38e9 / (1 - 0.23 * 0.23));
}

// Requirement: an unknown name shall be an error naming it and listing the valid names.
TEST(Expression, UnknownNameIsNamed) {
  const std::string m = error_of("x + z");
  EXPECT_NE(m.find("unknown name 'z'"), std::string::npos) << m;
  EXPECT_NE(m.find("variables: x, y"), std::string::npos) << m;
  EXPECT_NE(m.find("constants: E, nu, P"), std::string::npos) << m;
  // a misspelt function is an unknown name too
  EXPECT_NE(error_of("sinn(x)").find("unknown name 'sinn'"), std::string::npos);
  // y is not a variable of a constant
  EXPECT_NE(error_of("2 * y", {}).find("unknown name 'y'"), std::string::npos);
}

// Requirement: a syntax error shall be an error with the parser's message and position.
TEST(Expression, SyntaxErrorsAreReported) {
  EXPECT_NE(error_of("x * (y").find("parenthesis"), std::string::npos) << error_of("x * (y");
  EXPECT_NE(error_of("2 *").find("Unexpected end of expression"), std::string::npos)
      << error_of("2 *");
  EXPECT_NE(error_of("").find("empty"), std::string::npos) << error_of("");
  EXPECT_NE(error_of("P y").find("position"), std::string::npos) << error_of("P y");
}

// Requirement: names of constants shall be identifiers, and the reserved names listed.
TEST(Expression, IdentifiersAndReservedNames) {
  EXPECT_TRUE(is_identifier("P"));
  EXPECT_TRUE(is_identifier("I_2"));
  EXPECT_FALSE(is_identifier("2P"));
  EXPECT_FALSE(is_identifier("_p"));
  EXPECT_FALSE(is_identifier("a-b"));
  EXPECT_FALSE(is_identifier(""));
  const std::vector<std::string>& r = reserved_names();
  for (const char* n : {"x", "y", "E", "nu", "pi", "sin"})
    EXPECT_NE(std::find(r.begin(), r.end(), n), r.end()) << n;
}

// Requirement: a moved expression shall still evaluate (its variables are bound by address).
TEST(Expression, MovedExpressionEvaluates) {
  Expression a("x + 2 * y", {"x", "y"}, {});
  Expression b = std::move(a);
  EXPECT_DOUBLE_EQ(b(1.0, 2.0), 5.0);
  std::vector<Expression> many;
  for (int i = 0; i < 20; ++i)
    many.emplace_back("x * " + std::to_string(i), std::vector<std::string>{"x", "y"},
                      std::vector<Constant>{});
  EXPECT_DOUBLE_EQ(many[7](3.0, 0.0), 21.0);
}

} // namespace
} // namespace psm::expr
