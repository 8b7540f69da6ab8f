// The loader's part of the expressions: the constants resolved in order, every expression key of
// the schema compiled with its variables (schema::Key::variables) and the constants, the
// cross-key rules of `exact:`; and the scene's helpers (case_expressions.h).
#include "common/cases/case_expressions.h"

#include "common/cases/schema.h"

#include <algorithm>
#include <cmath>

namespace psm::cases {

namespace {

std::vector<expr::Constant> material_constants(double e, double nu) {
  return {{"E", e}, {"nu", nu}};
}

/// Every expression below `key` in the normalised tree `n`, compiled (numbers are skipped).
void compile_all(const schema::Key& key, const YAML::Node& n, const std::string& path,
                 const std::vector<expr::Constant>& constants, const std::string& file) {
  if (!n.IsDefined() || n.IsNull()) return;
  const auto child_path = [&](const std::string& name) {
    return path.empty() ? name : path + "." + name;
  };
  switch (key.type) {
  case schema::Type::map:
    for (const schema::Key& c : key.children)
      compile_all(c, n[c.name], child_path(c.name), constants, file);
    return;
  case schema::Type::list: {
    schema::Key item = key; // each item is a map of the list's keys
    item.type = schema::Type::map;
    for (std::size_t i = 0; i < n.size(); ++i)
      compile_all(item, n[i], child_path(std::to_string(i)), constants, file);
    return;
  }
  case schema::Type::real_list:
    for (std::size_t i = 0; i < n.size(); ++i)
      compile_all(key.children[0], n[i], child_path(std::to_string(i)), constants, file);
    return;
  case schema::Type::expression:
    if (schema::parse_double(n.Scalar())) return;
    try {
      expr::Expression(n.Scalar(), key.variables, constants);
    } catch (const expr::ExpressionError& e) {
      throw CaseError(file, path, n.Scalar(), std::string("bad expression: ") + e.what());
    }
    return;
  default:
    return;
  }
}

} // namespace

namespace schema {

std::vector<std::pair<std::string, double>> check_expressions(const YAML::Node& norm,
                                                              const std::string& file) {
  const YAML::Node m = norm["material"];
  std::vector<expr::Constant> constants = material_constants(
      *parse_double(m["youngs_modulus"].Scalar()), *parse_double(m["poissons_ratio"].Scalar()));
  std::vector<std::pair<std::string, double>> resolved;
  const std::vector<std::string>& reserved = expr::reserved_names();
  for (const auto& item : norm["constants"]) {
    const std::string name = item.first.Scalar(), text = item.second.Scalar();
    const std::string key = "constants." + name;
    if (!expr::is_identifier(name))
      throw CaseError(file, key, text,
                      "not a valid name: a constant's name is a letter, then letters, digits "
                      "or _");
    if (std::find(reserved.begin(), reserved.end(), name) != reserved.end())
      throw CaseError(file, key, text,
                      "the name '" + name +
                          "' is reserved (the variables x, y, t, the material's E and nu, pi "
                          "and the functions: " +
                          join(reserved) + ")");
    double value = 0.0;
    try {
      value = expr::evaluate_constant(text, constants);
    } catch (const expr::ExpressionError& e) {
      throw CaseError(file, key, text,
                      std::string("bad expression: ") + e.what() +
                          "; a constant may use E, nu and the constants before it");
    }
    if (!std::isfinite(value))
      throw CaseError(file, key, text,
                      "not a finite number: the expression gives " + format_double(value));
    constants.push_back({name, value});
    resolved.emplace_back(name, value);
  }
  for (const Key& c : root().children)
    if (c.name != "constants") compile_all(c, norm[c.name], c.name, constants, file);

  // exact: the displacement and the three stresses, all or none; the point needs them.
  const YAML::Node x = norm["exact"];
  std::vector<std::string> given, missing;
  for (const char* k : {"ux", "uy", "sxx", "syy", "sxy"})
    (x[k].IsDefined() ? given : missing).push_back(k);
  if (!given.empty() && !missing.empty())
    throw CaseError(file, "exact." + missing.front(), "",
                    "missing: an exact solution gives ux, uy, sxx, syy and sxy (here " +
                        join(given) + ")");
  if (given.empty() && x["stress_point"].IsDefined())
    throw CaseError(file, "exact.stress_point", as_written(x["stress_point"]),
                    "needs the exact solution: exact.ux, uy, sxx, syy, sxy");
  if (!given.empty() && norm["model"]["features"].Scalar() != "elastic")
    throw CaseError(file, "exact", "",
                    "an exact solution is for elastic scenes (here model.features = " +
                        norm["model"]["features"].Scalar() + ")");
  return resolved;
}

} // namespace schema

std::vector<expr::Constant> expression_constants(const CaseSpec& spec) {
  std::vector<expr::Constant> c =
      material_constants(spec.material.youngs_modulus, spec.material.poissons_ratio);
  for (const auto& [name, value] : spec.constants)
    c.push_back({name, value});
  return c;
}

expr::Expression compile_xy(const CaseSpec& spec, const std::string& text, const std::string& key) {
  try {
    return expr::Expression(text, {"x", "y"}, expression_constants(spec));
  } catch (const expr::ExpressionError& e) {
    throw CaseError(spec.file, key, text, std::string("bad expression: ") + e.what());
  }
}

SpatialValue::SpatialValue(const CaseSpec& spec, double value, const std::string& expression,
                           const std::string& key)
    : value_(value) {
  if (expression.empty()) return;
  expr::Expression e = compile_xy(spec, expression, key);
  if (e.is_constant())
    value_ = e(0.0, 0.0);
  else
    expression_.emplace(std::move(e));
}

} // namespace psm::cases
