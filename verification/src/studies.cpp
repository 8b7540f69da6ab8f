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

/// One run block: case, solver, set, and for_each (one or more axes; their cartesian product,
/// the last axis fastest).
std::vector<RunSpec> runs_of(const YAML::Node& n, const std::string& file, const std::string& id,
                             const std::string& where) {
  if (!n.IsMap()) fail(file, id, where, "must be a map {case, solver, set, for_each}");
  only_keys(n, {"case", "solver", "set", "for_each"}, file, id, where + ".");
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
    only_keys(n, {"id", "title", "label", "runs", "columns", "timeout"}, path, s.id, "");
    s.title = scalar(n["title"], path, s.id, "title");
    s.label = n["label"] ? scalar(n["label"], path, s.id, "label") : "report";
    if (s.label != "report" && s.label != "full")
      fail(path, s.id, "label", "'" + s.label + "' (valid: report, full)");
    if (n["timeout"]) {
      const std::optional<double> t = parse_number(scalar(n["timeout"], path, s.id, "timeout"));
      if (!t || !(*t > 0.0)) fail(path, s.id, "timeout", "must be a number of seconds > 0");
      s.timeout_seconds = *t;
    }
    if (!n["runs"] || !n["runs"].IsSequence() || n["runs"].size() == 0)
      fail(path, s.id, "runs", "missing (a list of run blocks)");
    for (size_t i = 0; i < n["runs"].size(); ++i)
      for (RunSpec& r : runs_of(n["runs"][i], path, s.id, "runs." + std::to_string(i)))
        s.runs.push_back(std::move(r));
    if (!n["columns"] || !n["columns"].IsSequence() || n["columns"].size() == 0)
      fail(path, s.id, "columns", "missing (a list of summary quantities)");
    for (const auto& c : n["columns"]) s.columns.push_back(scalar(c, path, s.id, "columns"));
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
  std::ostringstream out;
  out << "solver,case";
  for (const std::string& k : keys) out << ',' << cell(k);
  out << ",status";
  for (const std::string& c : study.columns) out << ',' << cell(c);
  out << '\n';
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    const RunSpec& r = study.runs[i];
    const Summary& s = outcomes[i].summary;
    out << r.solver << ',' << cell(r.case_name);
    for (const std::string& k : keys) {
      std::string v;
      for (const auto& [rk, rv] : r.overrides)
        if (rk == k) v = rv;
      out << ',' << cell(v);
    }
    out << ',' << (s.count("status") ? s.at("status") : "?");
    for (const std::string& c : study.columns) out << ',' << cell(s.count(c) ? s.at(c) : "");
    out << '\n';
  }
  return out.str();
}

}  // namespace psm::verify
