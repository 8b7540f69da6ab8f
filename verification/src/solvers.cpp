#include "verification/src/solvers.h"

#include "common/cases/case_spec.h"
#include "verification/src/checks.h"
#include "verification/src/yaml_file.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#ifndef PSM_SOURCE_DIR
#error "PSM_SOURCE_DIR must be defined"
#endif

namespace psm::verification {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& solver, const std::string& key,
                      const std::string& problem) {
  throw std::runtime_error(file + ": solver '" + solver + "': " + key + ": " + problem);
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v)
    s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::vector<std::string> texts(const YAML::Node& n, const std::string& file,
                               const std::string& solver, const std::string& key) {
  if (!n) return {};
  if (!n.IsSequence()) bad(file, solver, key, "must be a list");
  std::vector<std::string> out;
  for (const auto& x : n) {
    if (!x.IsScalar()) bad(file, solver, key, "every item must be text");
    out.push_back(x.Scalar());
  }
  return out;
}

/// Each {name} of an argument template must be a placeholder; {set} must be the whole argument.
void check_template(const std::string& arg, const std::string& file, const std::string& solver,
                    const std::string& key) {
  for (size_t open = arg.find('{'); open != std::string::npos; open = arg.find('{', open + 1)) {
    const size_t close = arg.find('}', open);
    if (close == std::string::npos) bad(file, solver, key, "'" + arg + "': '{' without '}'");
    const std::string name = arg.substr(open + 1, close - open - 1);
    if (!contains(kPlaceholders, name))
      bad(file, solver, key,
          "'" + arg + "': unknown placeholder {" + name + "} (valid: " + joined(kPlaceholders) +
              ")");
    if (name == "set" && arg != "{set}")
      bad(file, solver, key, "'" + arg + "': {set} must be an argument of its own");
  }
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string g_registry_file = PSM_SOURCE_DIR "/verification/solvers.yaml";
std::unique_ptr<SolverRegistry> g_registry;
std::mutex g_registry_mutex;

} // namespace

const SolverEntry* SolverRegistry::find(const std::string& name) const {
  for (const SolverEntry& s : solvers)
    if (s.name == name) return &s;
  return nullptr;
}

const SolverEntry& SolverRegistry::at(const std::string& name) const {
  if (const SolverEntry* s = find(name)) return *s;
  throw std::invalid_argument("'" + name + "' is not a solver of " + file + " (valid: " + names() +
                              ")");
}

std::string SolverRegistry::names() const {
  std::vector<std::string> n;
  for (const SolverEntry& s : solvers)
    n.push_back(s.name);
  return joined(n);
}

SolverRegistry load_solver_registry(const std::string& path) {
  SolverRegistry r;
  r.file = path;
  for (const auto& n : load_list(path, "solvers")) {
    SolverEntry s;
    s.name = n["name"] && n["name"].IsScalar() ? n["name"].Scalar() : "";
    if (s.name.empty()) bad(path, "?", "name", "missing");
    if (r.find(s.name)) bad(path, s.name, "name", "used twice");
    std::vector<std::string> keys;
    for (const auto& kv : n)
      keys.push_back(kv.first.Scalar());
    std::string message;
    if (const std::string k = unknown_key(
            keys, {"name", "description", "command", "requires", "features", "label", "mpi"},
            &message);
        !k.empty())
      bad(path, s.name, k, message);
    if (n["description"]) s.description = n["description"].Scalar();
    if (n["label"]) s.label = n["label"].Scalar();
    if (n["mpi"]) {
      const std::string m = n["mpi"].IsScalar() ? n["mpi"].Scalar() : "a list or map";
      if (m != "true" && m != "false") bad(path, s.name, "mpi", "'" + m + "' (valid: true, false)");
      s.mpi = m == "true";
    }
    s.command = texts(n["command"], path, s.name, "command");
    if (s.command.empty()) bad(path, s.name, "command", "missing (a list: executable, arguments)");
    for (size_t i = 0; i < s.command.size(); ++i)
      check_template(s.command[i], path, s.name, "command." + std::to_string(i));
    if (s.command[0].find('{') != std::string::npos && s.command[0].rfind("{build}", 0) != 0)
      bad(path, s.name, "command.0", "the executable may use only {build}, at its start");
    s.requires_programs = texts(n["requires"], path, s.name, "requires");
    for (const std::string& p : s.requires_programs)
      check_template(p, path, s.name, "requires");
    s.features = texts(n["features"], path, s.name, "features");
    for (const std::string& f : s.features)
      if (!contains(kCaseFeatures, f))
        bad(path, s.name, "features",
            "'" + f + "' is not a case feature (valid: " + joined(kCaseFeatures) + ")");
    r.solvers.push_back(std::move(s));
  }
  if (r.solvers.empty()) throw std::runtime_error(path + ": 'solvers' is empty");
  return r;
}

void use_solver_registry(const std::string& path) {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  g_registry_file = path;
  g_registry.reset();
}

const SolverRegistry& solver_registry() {
  std::lock_guard<std::mutex> lock(g_registry_mutex);
  if (!g_registry)
    g_registry = std::make_unique<SolverRegistry>(load_solver_registry(g_registry_file));
  return *g_registry;
}

std::vector<std::string> expand_command(const SolverEntry& s, const CommandValues& v) {
  std::vector<std::string> args;
  for (const std::string& t : s.command) {
    if (t == "{set}") {
      for (const auto& [k, value] : v.overrides)
        args.insert(args.end(), {"--set", k + "=" + value});
      continue;
    }
    std::string a = replace_all(t, "{build}", v.build);
    a = replace_all(a, "{case}", v.case_file);
    a = replace_all(a, "{out}", v.out);
    args.push_back(replace_all(a, "{threads}", std::to_string(v.threads)));
  }
  return args;
}

std::string find_program(const std::string& name_or_path, const std::string& build) {
  const std::string p = replace_all(name_or_path, "{build}", build);
  if (p.find('/') != std::string::npos) return ::access(p.c_str(), X_OK) == 0 ? p : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/" + p;
    if (fs::is_regular_file(candidate) && ::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string unavailable_reason(const SolverEntry& s, const std::string& build) {
  for (const std::string& p : s.requires_programs)
    if (find_program(p, build).empty())
      return p + (p.find('/') == std::string::npos ? " not found on PATH"
                                                   : " is not there (or not executable)");
  return "";
}

std::vector<std::string>
case_features(const std::string& case_file,
              const std::vector<std::pair<std::string, std::string>>& set) {
  std::vector<cases::Override> overrides;
  for (const auto& [k, v] : set)
    overrides.push_back({k, v});
  const cases::CaseSpec spec = cases::load_case(case_file, overrides, cases::Registries{});
  std::vector<std::string> f = {std::string(model::name_of(spec.model.features))};
  for (const cases::BoundaryCondition& bc : spec.boundary_conditions)
    if ((bc.has_vx || bc.has_vy) && !contains(f, "displacement-control"))
      f.push_back("displacement-control");
  if (!spec.inclusions.empty() || !spec.regions.empty()) f.push_back("inclusions");
  if (spec.outputs.cst_comparison) f.push_back("cst-comparison");
  return f;
}

std::string missing_features(const SolverEntry& s, const std::vector<std::string>& wanted) {
  std::vector<std::string> missing;
  for (const std::string& f : wanted)
    if (!contains(s.features, f)) missing.push_back(f);
  return joined(missing);
}

} // namespace psm::verification
