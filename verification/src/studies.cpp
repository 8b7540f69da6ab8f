#include "verification/src/studies.h"

#include "verification/src/solvers.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "verification/src/yaml_file.h"

namespace psm::verify {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& study, const std::string& key,
                       const std::string& problem) {
  throw std::runtime_error(file + ": study '" + study + "': " + key + ": " + problem);
}

void only_keys(const YAML::Node& n, const std::vector<std::string>& valid, const std::string& file,
               const std::string& study, const std::string& where) {
  std::vector<std::string> keys;
  for (const auto& kv : n) keys.push_back(kv.first.Scalar());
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
  if (!n.IsMap()) fail(file, id, where, "must be a map {case, solver, set, for_each, line, repeat}");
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

/// `lines:` {x, y, along, labels, along_scale, relative_to, targets, cost_to_match}; its quantities
/// must be columns of the study and its line names lines of its run blocks.
LinesSpec lines_of(const YAML::Node& n, const Study& s, const std::string& file) {
  const std::string w = "lines";
  if (!n.IsMap()) fail(file, s.id, w, "must be a map {x, y, along, ...}");
  only_keys(n, {"x", "y", "along", "x_label", "y_label", "along_label", "along_scale",
                "relative_to", "targets", "cost_to_match"},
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
    for (const auto& [k, v] : r.overrides) along_found = along_found || k == l.along;
  if (!along_found) fail(file, s.id, w + ".along", "'" + l.along + "' is set by none of the runs");
  l.x_label = n["x_label"] ? scalar(n["x_label"], file, s.id, w + ".x_label") : l.x;
  l.y_label = n["y_label"] ? scalar(n["y_label"], file, s.id, w + ".y_label") : l.y;
  l.along_label = n["along_label"] ? scalar(n["along_label"], file, s.id, w + ".along_label") : l.along;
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
    if (!m.IsSequence()) fail(file, s.id, w + ".cost_to_match", "must be a list of [cheap, accurate]");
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
  for (const auto& v : n) out.push_back(scalar(v, file, study, key));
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

TableSpec table_of(const YAML::Node& n, const Study& s, const std::string& file) {
  const std::string w = "table";
  if (!n.IsMap()) fail(file, s.id, w, "must be a map {rows, columns, cells, ...}");
  only_keys(n, {"rows", "columns", "cells", "row_quantities", "format", "scale"}, file, s.id, w + ".");
  TableSpec t;
  if (!n["rows"]) fail(file, s.id, w + ".rows", "missing (a list of keys)");
  t.rows = scalars(n["rows"], file, s.id, w + ".rows");
  if (n["columns"]) t.columns = scalar(n["columns"], file, s.id, w + ".columns");
  std::vector<std::string> keys = t.rows;
  if (!t.columns.empty()) keys.push_back(t.columns);
  for (const std::string& k : keys)
    if (!is_run_key(s, k))
      fail(file, s.id, w, "'" + k + "' is not line, solver, case or an override of the runs");
  if (!n["cells"]) fail(file, s.id, w + ".cells", "missing (a list of the study's columns)");
  t.cells = scalars(n["cells"], file, s.id, w + ".cells");
  if (n["row_quantities"]) t.row_quantities = scalars(n["row_quantities"], file, s.id, w + ".row_quantities");
  for (const std::vector<std::string>* list : {&t.cells, &t.row_quantities})
    for (const std::string& q : *list)
      if (!contains(s.columns, q)) fail(file, s.id, w, "'" + q + "' is not one of the study's columns");
  if (n["format"]) t.format = scalar(n["format"], file, s.id, w + ".format");
  if (t.format.size() < 2 || t.format[0] != '%' || t.format.find('%', 1) != std::string::npos ||
      t.format.find_first_of("eEfgG") != t.format.size() - 1)
    fail(file, s.id, w + ".format", "'" + t.format + "' (valid: one printf conversion of a double: %.3g, %.2e, %.1f)");
  if (n["scale"]) t.scale = number_of(n["scale"], file, s.id, w + ".scale");
  return t;
}

std::vector<FactSpec> facts_of(const YAML::Node& n, const Study& s, const std::string& file) {
  if (!n.IsSequence() || n.size() == 0) fail(file, s.id, "facts", "must be a non-empty list");
  std::vector<FactSpec> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string w = "facts." + std::to_string(i);
    if (!n[i].IsMap()) fail(file, s.id, w, "must be a map {text, quantity, reduce, line, format}");
    only_keys(n[i], {"text", "quantity", "reduce", "line", "format"}, file, s.id, w + ".");
    FactSpec f;
    f.text = scalar(n[i]["text"], file, s.id, w + ".text");
    f.quantity = scalar(n[i]["quantity"], file, s.id, w + ".quantity");
    if (!contains(s.columns, f.quantity))
      fail(file, s.id, w + ".quantity", "'" + f.quantity + "' is not one of the study's columns");
    f.reduce = scalar(n[i]["reduce"], file, s.id, w + ".reduce");
    if (f.reduce != "max" && f.reduce != "min" && f.reduce != "max_abs")
      fail(file, s.id, w + ".reduce", "'" + f.reduce + "' (valid: max, min, max_abs)");
    if (n[i]["line"]) {
      f.line = scalar(n[i]["line"], file, s.id, w + ".line");
      if (!contains(s.run_lines, f.line))
        fail(file, s.id, w + ".line", "'" + f.line + "' is not the line of any run block");
    }
    if (n[i]["format"]) f.format = scalar(n[i]["format"], file, s.id, w + ".format");
    out.push_back(f);
  }
  return out;
}

}  // namespace

std::vector<Study> load_studies(const std::string& path) {
  const YAML::Node items = load_list(path, "studies");
  std::vector<Study> studies;
  for (const auto& n : items) {
    Study s;
    s.id = n["id"] && n["id"].IsScalar() ? n["id"].Scalar() : "";
    if (s.id.empty()) fail(path, "?", "id", "missing");
    for (const Study& other : studies)
      if (other.id == s.id) fail(path, s.id, "id", "used twice");
    only_keys(n, {"id", "title", "label", "runs", "columns", "timeout", "repeat", "lines", "table",
                  "facts", "export"},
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
      if (n["lines"] && line.empty()) fail(path, s.id, where + ".line", "missing (the study has lines)");
      if (n["export"] && line.empty()) fail(path, s.id, where + ".line", "missing (the study exports files)");
      for (int k = 0; k < repeat; ++k)
        for (RunSpec r : block) {
          r.repetition = k;
          s.runs.push_back(std::move(r));
          s.run_lines.push_back(line);
        }
    }
    if (!n["columns"] || !n["columns"].IsSequence() || n["columns"].size() == 0)
      fail(path, s.id, "columns", "missing (a list of summary quantities)");
    for (const auto& c : n["columns"]) s.columns.push_back(scalar(c, path, s.id, "columns"));
    if (n["lines"]) s.lines = lines_of(n["lines"], s, path);
    if (n["table"]) s.table = table_of(n["table"], s, path);
    if (n["facts"]) s.facts = facts_of(n["facts"], s, path);
    if (n["export"]) {
      s.exports = scalars(n["export"], path, s.id, "export");
      for (size_t i = 0; i < s.runs.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (s.run_lines[i] == s.run_lines[j] && s.runs[i].repetition == 0 && s.runs[j].repetition == 0)
            fail(path, s.id, "export", "line '" + s.run_lines[i] + "' has more than one run (export needs one per line)");
    }
    studies.push_back(std::move(s));
  }
  return studies;
}

std::string study_csv(const Study& study, const std::vector<RunOutcome>& outcomes) {
  std::vector<std::string> keys;  // every override key, in first-seen order
  for (const RunSpec& r : study.runs)
    for (const auto& [k, v] : r.overrides)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  const auto cell = [](std::string v) {
    if (v.find_first_of(",\"\n") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  const bool lines = std::any_of(study.run_lines.begin(), study.run_lines.end(),
                                [](const std::string& l) { return !l.empty(); });
  const bool repeated = std::any_of(study.runs.begin(), study.runs.end(),
                                   [](const RunSpec& r) { return r.repetition > 0; });
  std::ostringstream out;
  out << "solver,case";
  if (lines) out << ",line";
  for (const std::string& k : keys) out << ',' << cell(k);
  if (repeated) out << ",repetition";
  out << ",status";
  for (const std::string& c : study.columns) out << ',' << cell(c);
  out << '\n';
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    const RunSpec& r = study.runs[i];
    const Summary& s = outcomes[i].summary;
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
    for (const std::string& c : study.columns) out << ',' << cell(s.count(c) ? s.at(c) : "");
    out << '\n';
  }
  return out.str();
}

}  // namespace psm::verify
