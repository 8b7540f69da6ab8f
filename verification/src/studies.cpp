#include "verification/src/studies.h"

#include "verification/src/solvers.h"
#include "verification/src/yaml_file.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace psm::verification {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& study, const std::string& key,
                       const std::string& problem) {
  throw std::runtime_error(file + ": study '" + study + "': " + key + ": " + problem);
}

void only_keys(const YAML::Node& n, const std::vector<std::string>& valid, const std::string& file,
               const std::string& study, const std::string& where) {
  std::vector<std::string> keys;
  for (const auto& kv : n)
    keys.push_back(kv.first.Scalar());
  std::string message;
  if (const std::string k = unknown_key(keys, valid, &message); !k.empty())
    fail(file, study, where + k, message);
}

std::string scalar(const YAML::Node& n, const std::string& file, const std::string& study,
                   const std::string& key) {
  if (!n || !n.IsScalar() || n.Scalar().empty()) fail(file, study, key, "missing (a single value)");
  return n.Scalar();
}

int repeat_of(const YAML::Node& n, const std::string& file, const std::string& id,
              const std::string& key) {
  const std::string text = scalar(n, file, id, key);
  const std::optional<double> r = parse_number(text);
  if (!r || *r != static_cast<int>(*r) || *r < 1 || *r > 20)
    fail(file, id, key, "'" + text + "' (valid: a whole number from 1 to 20)");
  return static_cast<int>(*r);
}

/// One run block: case, solver, set, and for_each (one or more axes; their cartesian product,
/// the last axis fastest); `line`, if given, into *line; `repeat`, if given, into *repeat.
std::vector<RunSpec> runs_of(const YAML::Node& n, const std::string& file, const std::string& id,
                             const std::string& where, std::string* line, int* repeat) {
  if (!n.IsMap())
    fail(file, id, where, "must be a map {case, solver, set, for_each, line, repeat}");
  only_keys(n, {"case", "solver", "set", "for_each", "line", "repeat"}, file, id, where + ".");
  *line = n["line"] ? scalar(n["line"], file, id, where + ".line") : "";
  if (n["repeat"]) *repeat = repeat_of(n["repeat"], file, id, where + ".repeat");
  RunSpec base;
  base.case_name = scalar(n["case"], file, id, where + ".case");
  base.solver = n["solver"] ? scalar(n["solver"], file, id, where + ".solver") : "psm";
  if (!solver_registry().find(base.solver))
    fail(file, id, where + ".solver",
         "'" + base.solver + "' is not a solver of " + solver_registry().file +
             " (valid: " + solver_registry().names() + ")");
  if (n["set"]) {
    if (!n["set"].IsMap()) fail(file, id, where + ".set", "must be a map of key: value");
    for (const auto& kv : n["set"])
      base.overrides.emplace_back(kv.first.Scalar(),
                                  scalar(kv.second, file, id, where + ".set." + kv.first.Scalar()));
  }
  std::vector<RunSpec> out = {base};
  if (!n["for_each"]) return out;
  if (!n["for_each"].IsMap() || n["for_each"].size() == 0)
    fail(file, id, where + ".for_each", "must be a map of key: [values]");
  for (const auto& axis : n["for_each"]) {
    const std::string key = axis.first.Scalar();
    if (!axis.second.IsSequence() || axis.second.size() == 0)
      fail(file, id, where + ".for_each." + key, "must be a non-empty list of values");
    std::vector<RunSpec> next;
    for (const RunSpec& r : out)
      for (const auto& v : axis.second) {
        RunSpec s = r;
        s.overrides.emplace_back(key, scalar(v, file, id, where + ".for_each." + key));
        next.push_back(s);
      }
    out = next;
  }
  return out;
}

double number_of(const YAML::Node& n, const std::string& file, const std::string& study,
                 const std::string& key) {
  const std::string text = scalar(n, file, study, key);
  const std::optional<double> v = parse_number(text);
  if (!v) fail(file, study, key, "'" + text + "' is not a number");
  return *v;
}

bool contains(const std::vector<std::string>& list, const std::string& s) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

/// A column of the study or one of its derived quantities.
bool is_quantity(const Study& s, const std::string& q) {
  if (contains(s.columns, q)) return true;
  for (const DerivedSpec& d : s.derived)
    if (d.name == q) return true;
  return false;
}

/// `lines:` {x, y, along, labels, along_scale, relative_to, targets, cost_to_match}; its quantities
/// must be columns of the study and its line names lines of its run blocks.
LinesSpec lines_of(const YAML::Node& n, const Study& s, const std::string& file) {
  const std::string w = "lines";
  if (!n.IsMap()) fail(file, s.id, w, "must be a map {x, y, along, ...}");
  only_keys(n,
            {"x", "y", "along", "x_label", "y_label", "along_label", "along_scale", "relative_to",
             "targets", "cost_to_match"},
            file, s.id, w + ".");
  LinesSpec l;
  l.x = scalar(n["x"], file, s.id, w + ".x");
  l.y = scalar(n["y"], file, s.id, w + ".y");
  for (const auto& [key, q] : {std::pair<std::string, std::string>{"x", l.x}, {"y", l.y}})
    if (!contains(s.columns, q))
      fail(file, s.id, w + "." + key, "'" + q + "' is not one of the study's columns");
  l.along = scalar(n["along"], file, s.id, w + ".along");
  bool along_found = false;
  for (const RunSpec& r : s.runs)
    for (const auto& [k, v] : r.overrides)
      along_found = along_found || k == l.along;
  if (!along_found) fail(file, s.id, w + ".along", "'" + l.along + "' is set by none of the runs");
  l.x_label = n["x_label"] ? scalar(n["x_label"], file, s.id, w + ".x_label") : l.x;
  l.y_label = n["y_label"] ? scalar(n["y_label"], file, s.id, w + ".y_label") : l.y;
  l.along_label =
      n["along_label"] ? scalar(n["along_label"], file, s.id, w + ".along_label") : l.along;
  if (n["along_scale"]) {
    l.along_scale = number_of(n["along_scale"], file, s.id, w + ".along_scale");
    if (!(l.along_scale > 0.0)) fail(file, s.id, w + ".along_scale", "must be a number > 0");
  }
  const auto a_line = [&](const YAML::Node& v, const std::string& key) {
    const std::string name = scalar(v, file, s.id, key);
    if (!contains(s.run_lines, name))
      fail(file, s.id, key, "'" + name + "' is not the line of any run block");
    return name;
  };
  if (n["relative_to"]) l.relative_to = a_line(n["relative_to"], w + ".relative_to");
  if (n["targets"]) {
    if (!n["targets"].IsSequence() || n["targets"].size() == 0)
      fail(file, s.id, w + ".targets", "must be a non-empty list of errors > 0");
    for (const auto& t : n["targets"]) {
      const double v = number_of(t, file, s.id, w + ".targets");
      if (!(v > 0.0)) fail(file, s.id, w + ".targets", "must be errors > 0");
      l.targets.push_back(v);
    }
  }
  if (n["cost_to_match"]) {
    const YAML::Node m = n["cost_to_match"];
    if (!m.IsSequence())
      fail(file, s.id, w + ".cost_to_match", "must be a list of [cheap, accurate]");
    for (const auto& pair : m) {
      if (!pair.IsSequence() || pair.size() != 2)
        fail(file, s.id, w + ".cost_to_match", "each entry must be [cheap line, accurate line]");
      l.match.emplace_back(a_line(pair[0], w + ".cost_to_match"),
                           a_line(pair[1], w + ".cost_to_match"));
    }
  }
  return l;
}

std::vector<std::string> scalars(const YAML::Node& n, const std::string& file,
                                 const std::string& study, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) fail(file, study, key, "must be a non-empty list");
  std::vector<std::string> out;
  for (const auto& v : n)
    out.push_back(scalar(v, file, study, key));
  return out;
}

/// A key a table may group by: line, solver, case, or an override some run sets.
bool is_run_key(const Study& s, const std::string& key) {
  if (key == "line" || key == "solver" || key == "case") return true;
  for (const RunSpec& r : s.runs)
    for (const auto& [k, v] : r.overrides)
      if (k == key) return true;
  return false;
}

/// A printf format of one double: %.3g, %.2e, %+.1f.
void check_format(const std::string& f, const std::string& file, const Study& s,
                  const std::string& key) {
  if (f.size() < 2 || f[0] != '%' || f.find('%', 1) != std::string::npos ||
      f.find_first_of("eEfgG") != f.size() - 1)
    fail(file, s.id, key,
         "'" + f + "' (valid: one printf conversion of a double: %.3g, %.2e, %.1f)");
}

CellSpec cell_of(const YAML::Node& n, const Study& s, const std::string& file,
                 const std::string& w) {
  CellSpec c;
  if (n.IsScalar()) {
    c.quantity = scalar(n, file, s.id, w);
  } else {
    if (!n.IsMap())
      fail(file, s.id, w, "must be a quantity or a map {quantity, title, format, scale, line}");
    only_keys(n, {"quantity", "title", "format", "scale", "line"}, file, s.id, w + ".");
    c.quantity = scalar(n["quantity"], file, s.id, w + ".quantity");
    if (n["title"]) c.title = scalar(n["title"], file, s.id, w + ".title");
    if (n["format"])
      check_format(c.format = scalar(n["format"], file, s.id, w + ".format"), file, s,
                   w + ".format");
    if (n["scale"]) c.scale = number_of(n["scale"], file, s.id, w + ".scale");
    if (n["line"]) {
      c.line = scalar(n["line"], file, s.id, w + ".line");
      if (!contains(s.run_lines, c.line))
        fail(file, s.id, w + ".line", "'" + c.line + "' is not the line of any run block");
    }
  }
  if (!is_quantity(s, c.quantity))
    fail(file, s.id, w, "'" + c.quantity + "' is not one of the study's columns");
  return c;
}

TableSpec table_of(const YAML::Node& n, const Study& s, const std::string& file,
                   const std::string& w, bool named) {
  if (!n.IsMap()) fail(file, s.id, w, "must be a map {rows, columns, cells, ...}");
  only_keys(n, {"name", "rows", "columns", "cells", "row_quantities", "format", "scale"}, file,
            s.id, w + ".");
  TableSpec t;
  if (named) {
    t.name = scalar(n["name"], file, s.id, w + ".name");
    for (char ch : t.name)
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_'))
        fail(file, s.id, w + ".name", "'" + t.name + "' (valid: letters, digits, - and _)");
  } else if (n["name"]) {
    t.name = scalar(n["name"], file, s.id, w + ".name");
  }
  if (!n["rows"]) fail(file, s.id, w + ".rows", "missing (a list of keys)");
  t.rows = scalars(n["rows"], file, s.id, w + ".rows");
  if (n["columns"]) t.columns = scalar(n["columns"], file, s.id, w + ".columns");
  std::vector<std::string> keys = t.rows;
  if (!t.columns.empty()) keys.push_back(t.columns);
  for (const std::string& k : keys)
    if (!is_run_key(s, k))
      fail(file, s.id, w, "'" + k + "' is not line, solver, case or an override of the runs");
  if (!n["cells"] || !n["cells"].IsSequence() || n["cells"].size() == 0)
    fail(file, s.id, w + ".cells", "missing (a list of the study's columns)");
  for (size_t i = 0; i < n["cells"].size(); ++i)
    t.cells.push_back(cell_of(n["cells"][i], s, file, w + ".cells." + std::to_string(i)));
  if (n["row_quantities"])
    t.row_quantities = scalars(n["row_quantities"], file, s.id, w + ".row_quantities");
  for (const std::string& q : t.row_quantities)
    if (!is_quantity(s, q)) fail(file, s.id, w, "'" + q + "' is not one of the study's columns");
  if (n["format"]) t.format = scalar(n["format"], file, s.id, w + ".format");
  check_format(t.format, file, s, w + ".format");
  if (n["scale"]) t.scale = number_of(n["scale"], file, s.id, w + ".scale");
  return t;
}

std::vector<FactSpec> facts_of(const YAML::Node& n, const Study& s, const std::string& file) {
  if (!n.IsSequence() || n.size() == 0) fail(file, s.id, "facts", "must be a non-empty list");
  static const std::vector<std::string> reduces = {
      "max", "min", "max_abs", "order", "crossing", "change", "relative_change", "tally"};
  std::vector<FactSpec> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string w = "facts." + std::to_string(i);
    if (!n[i].IsMap())
      fail(file, s.id, w, "must be a map {text, quantity, reduce, line, format, ...}");
    only_keys(n[i],
              {"name", "text", "quantity", "reduce", "line", "along", "per", "value", "format",
               "scale", "expect"},
              file, s.id, w + ".");
    FactSpec f;
    if (n[i]["name"]) f.name = scalar(n[i]["name"], file, s.id, w + ".name");
    f.text = scalar(n[i]["text"], file, s.id, w + ".text");
    f.quantity = scalar(n[i]["quantity"], file, s.id, w + ".quantity");
    if (!is_quantity(s, f.quantity))
      fail(file, s.id, w + ".quantity", "'" + f.quantity + "' is not one of the study's columns");
    f.reduce = scalar(n[i]["reduce"], file, s.id, w + ".reduce");
    if (!contains(reduces, f.reduce))
      fail(file, s.id, w + ".reduce",
           "'" + f.reduce +
               "' (valid: max, min, max_abs, order, crossing, change, relative_change, tally)");
    if (n[i]["line"]) {
      f.line = scalar(n[i]["line"], file, s.id, w + ".line");
      if (!contains(s.run_lines, f.line))
        fail(file, s.id, w + ".line", "'" + f.line + "' is not the line of any run block");
    }
    const bool needs_along = f.reduce == "order" || f.reduce == "crossing" ||
                             f.reduce == "change" || f.reduce == "relative_change";
    if (n[i]["along"]) f.along = scalar(n[i]["along"], file, s.id, w + ".along");
    if (needs_along && f.along.empty())
      fail(file, s.id, w + ".along", "missing (reduce " + f.reduce + " needs it)");
    if (!f.along.empty() && !is_run_key(s, f.along))
      fail(file, s.id, w + ".along",
           "'" + f.along + "' is not line, solver, case or an override of the runs");
    if (n[i]["per"]) {
      f.per = scalar(n[i]["per"], file, s.id, w + ".per");
      if (!is_run_key(s, f.per))
        fail(file, s.id, w + ".per",
             "'" + f.per + "' is not line, solver, case or an override of the runs");
    }
    if (f.reduce == "crossing") {
      if (!n[i]["value"]) fail(file, s.id, w + ".value", "missing (reduce crossing needs it)");
      f.value = number_of(n[i]["value"], file, s.id, w + ".value");
    }
    if (n[i]["format"]) f.format = scalar(n[i]["format"], file, s.id, w + ".format");
    if (f.reduce != "tally") check_format(f.format, file, s, w + ".format");
    if (n[i]["scale"]) f.scale = number_of(n[i]["scale"], file, s.id, w + ".scale");
    if (const YAML::Node e = n[i]["expect"]) {
      const std::string we = w + ".expect";
      if (!e.IsMap() || e.size() != 1)
        fail(file, s.id, we,
             "must be one of {between: [lo, hi]}, {at_most: x}, {at_least: x}, {abs_below: FACT}");
      f.expect = e.begin()->first.Scalar();
      const YAML::Node v = e.begin()->second;
      if (f.expect == "between") {
        if (!v.IsSequence() || v.size() != 2) fail(file, s.id, we + ".between", "must be [lo, hi]");
        f.lo = number_of(v[0], file, s.id, we + ".between.0");
        f.hi = number_of(v[1], file, s.id, we + ".between.1");
        if (!(f.lo < f.hi)) fail(file, s.id, we + ".between", "lo must be below hi");
      } else if (f.expect == "at_most" || f.expect == "at_least") {
        f.lo = f.hi = number_of(v, file, s.id, we + "." + f.expect);
      } else if (f.expect == "abs_below") {
        f.other = scalar(v, file, s.id, we + ".abs_below");
        const bool known = std::any_of(out.begin(), out.end(),
                                       [&](const FactSpec& g) { return g.name == f.other; });
        if (!known)
          fail(file, s.id, we + ".abs_below",
               "'" + f.other + "' is not the name of a fact before this one");
      } else {
        fail(file, s.id, we, "'" + f.expect + "' (valid: between, at_most, at_least, abs_below)");
      }
      if (f.reduce == "tally" || f.reduce == "change" || !f.per.empty())
        fail(file, s.id, we, "only for a fact of one number (not tally, change or per)");
    }
    for (const FactSpec& g : out)
      if (!f.name.empty() && g.name == f.name)
        fail(file, s.id, w + ".name", "'" + f.name + "' used twice");
    out.push_back(f);
  }
  return out;
}

DerivedSpec derived_of(const YAML::Node& n, const Study& s, const std::string& file,
                       const std::string& w) {
  if (!n.IsMap())
    fail(file, s.id, w,
         "must be a map {name, of, relative_to | reference | relative_to_value | times, match}");
  only_keys(n, {"name", "of", "relative_to", "reference", "relative_to_value", "times", "match"},
            file, s.id, w + ".");
  DerivedSpec d;
  d.name = scalar(n["name"], file, s.id, w + ".name");
  if (is_quantity(s, d.name))
    fail(file, s.id, w + ".name", "'" + d.name + "' is already a column or a derived quantity");
  d.of = scalar(n["of"], file, s.id, w + ".of");
  if (!is_quantity(s, d.of))
    fail(file, s.id, w + ".of", "'" + d.of + "' is not one of the study's columns");
  for (const char* k : {"relative_to", "reference", "relative_to_value", "times"})
    if (n[k]) {
      if (!d.kind.empty())
        fail(file, s.id, w, "give one of relative_to, reference, relative_to_value, times");
      d.kind = k;
    }
  if (d.kind.empty())
    fail(file, s.id, w, "missing one of relative_to, reference, relative_to_value, times");
  if (d.kind == "relative_to" || d.kind == "reference") {
    d.line = scalar(n[d.kind], file, s.id, w + "." + d.kind);
    if (!contains(s.run_lines, d.line))
      fail(file, s.id, w + "." + d.kind, "'" + d.line + "' is not the line of any run block");
    if (n["match"]) d.match = scalars(n["match"], file, s.id, w + ".match");
    for (const std::string& k : d.match)
      if (!is_run_key(s, k))
        fail(file, s.id, w + ".match",
             "'" + k + "' is not solver, case or an override of the runs");
  } else if (n["match"]) {
    fail(file, s.id, w + ".match", "only with relative_to or reference");
  }
  if (d.kind == "relative_to_value") {
    d.value = number_of(n["relative_to_value"], file, s.id, w + ".relative_to_value");
    if (d.value == 0.0) fail(file, s.id, w + ".relative_to_value", "must not be 0");
  }
  if (d.kind == "times") {
    d.times = scalar(n["times"], file, s.id, w + ".times");
    if (!is_quantity(s, d.times))
      fail(file, s.id, w + ".times", "'" + d.times + "' is not one of the study's columns");
  }
  return d;
}

CurvesSpec curves_of(const YAML::Node& n, const Study& s, const std::string& file) {
  if (!n.IsMap()) fail(file, s.id, "curves", "must be a map {file, x, y}");
  only_keys(n, {"file", "x", "y"}, file, s.id, "curves.");
  return {scalar(n["file"], file, s.id, "curves.file"), scalar(n["x"], file, s.id, "curves.x"),
          scalar(n["y"], file, s.id, "curves.y")};
}

} // namespace

std::vector<Study> load_studies(const std::string& path) {
  const YAML::Node items = load_list(path, "studies");
  std::vector<Study> studies;
  for (const auto& n : items) {
    Study s;
    s.id = n["id"] && n["id"].IsScalar() ? n["id"].Scalar() : "";
    if (s.id.empty()) fail(path, "?", "id", "missing");
    for (const Study& other : studies)
      if (other.id == s.id) fail(path, s.id, "id", "used twice");
    only_keys(n,
              {"id", "title", "label", "runs", "columns", "timeout", "repeat", "lines", "table",
               "facts", "export", "derived", "curves"},
              path, s.id, "");
    s.title = scalar(n["title"], path, s.id, "title");
    s.label = n["label"] ? scalar(n["label"], path, s.id, "label") : "report";
    if (s.label != "report" && s.label != "full")
      fail(path, s.id, "label", "'" + s.label + "' (valid: report, full)");
    if (n["timeout"]) {
      const std::optional<double> t = parse_number(scalar(n["timeout"], path, s.id, "timeout"));
      if (!t || !(*t > 0.0)) fail(path, s.id, "timeout", "must be a number of seconds > 0");
      s.timeout_seconds = *t;
    }
    if (n["repeat"]) s.repeat = repeat_of(n["repeat"], path, s.id, "repeat");
    if (!n["runs"] || !n["runs"].IsSequence() || n["runs"].size() == 0)
      fail(path, s.id, "runs", "missing (a list of run blocks)");
    for (size_t i = 0; i < n["runs"].size(); ++i) {
      const std::string where = "runs." + std::to_string(i);
      std::string line;
      int repeat = s.repeat;
      std::vector<RunSpec> block = runs_of(n["runs"][i], path, s.id, where, &line, &repeat);
      if (n["lines"] && line.empty())
        fail(path, s.id, where + ".line", "missing (the study has lines)");
      if ((n["export"] || n["curves"]) && line.empty())
        fail(path, s.id, where + ".line", "missing (the study exports files)");
      for (int k = 0; k < repeat; ++k)
        for (RunSpec r : block) {
          r.repetition = k;
          s.runs.push_back(std::move(r));
          s.run_lines.push_back(line);
        }
    }
    if (!n["columns"] || !n["columns"].IsSequence() || n["columns"].size() == 0)
      fail(path, s.id, "columns", "missing (a list of summary quantities)");
    for (const auto& c : n["columns"])
      s.columns.push_back(scalar(c, path, s.id, "columns"));
    if (n["lines"]) s.lines = lines_of(n["lines"], s, path);
    if (const YAML::Node d = n["derived"]) {
      if (!d.IsSequence() || d.size() == 0) fail(path, s.id, "derived", "must be a non-empty list");
      for (size_t i = 0; i < d.size(); ++i)
        s.derived.push_back(derived_of(d[i], s, path, "derived." + std::to_string(i)));
    }
    if (const YAML::Node t = n["table"]) {
      if (t.IsSequence()) {
        for (size_t i = 0; i < t.size(); ++i) {
          s.tables.push_back(table_of(t[i], s, path, "table." + std::to_string(i), true));
          for (size_t j = 0; j + 1 < s.tables.size(); ++j)
            if (s.tables[j].name == s.tables.back().name)
              fail(path, s.id, "table." + std::to_string(i) + ".name",
                   "'" + s.tables.back().name + "' used twice");
        }
      } else {
        s.tables.push_back(table_of(t, s, path, "table", false));
      }
    }
    if (n["curves"]) s.curves = curves_of(n["curves"], s, path);
    if (n["facts"]) s.facts = facts_of(n["facts"], s, path);
    if (n["export"] || n["curves"]) {
      if (n["export"]) s.exports = scalars(n["export"], path, s.id, "export");
      for (size_t i = 0; i < s.runs.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (s.run_lines[i] == s.run_lines[j] && s.runs[i].repetition == 0 &&
              s.runs[j].repetition == 0)
            fail(path, s.id, "export",
                 "line '" + s.run_lines[i] + "' has more than one run (export needs one per line)");
    }
    studies.push_back(std::move(s));
  }
  return studies;
}

std::string study_csv(const Study& study, const std::vector<RunOutcome>& outcomes) {
  std::vector<std::string> keys; // every override key, in first-seen order
  for (const RunSpec& r : study.runs)
    for (const auto& [k, v] : r.overrides)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  const auto cell = [](std::string v) {
    if (v.find_first_of(",\"\n") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v)
      q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  const bool lines = std::any_of(study.run_lines.begin(), study.run_lines.end(),
                                 [](const std::string& l) { return !l.empty(); });
  const bool repeated = std::any_of(study.runs.begin(), study.runs.end(),
                                    [](const RunSpec& r) { return r.repetition > 0; });
  std::ostringstream out;
  out << "solver,case";
  if (lines) out << ",line";
  for (const std::string& k : keys)
    out << ',' << cell(k);
  if (repeated) out << ",repetition";
  out << ",status";
  std::vector<std::string> quantities = study.columns;
  for (const DerivedSpec& d : study.derived)
    quantities.push_back(d.name);
  for (const std::string& c : quantities)
    out << ',' << cell(c);
  out << '\n';
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    const RunSpec& r = study.runs[i];
    const RunSummary& s = outcomes[i].summary;
    out << r.solver << ',' << cell(r.case_name);
    if (lines) out << ',' << cell(i < study.run_lines.size() ? study.run_lines[i] : "");
    for (const std::string& k : keys) {
      std::string v;
      for (const auto& [rk, rv] : r.overrides)
        if (rk == k) v = rv;
      out << ',' << cell(v);
    }
    if (repeated) out << ',' << r.repetition;
    out << ',' << (s.count("status") ? s.at("status") : "?");
    for (const std::string& c : quantities)
      out << ',' << cell(s.count(c) ? s.at(c) : "");
    out << '\n';
  }
  return out.str();
}

} // namespace psm::verification
