#include "verification/src/baseline.h"

#include "common/io/atomic_file.h"
#include "common/io/curve.h"
#include "verification/src/solvers.h"
#include "verification/src/yaml_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace psm::verification {

namespace fs = std::filesystem;

namespace {

bool applies(const ToleranceRule& r, const std::string& key,
             const std::map<std::string, double>& run) {
  if (key.find(r.match) == std::string::npos) return false;
  for (const std::string& q : r.runs_with)
    if (!run.count(q)) return false;
  return true;
}

} // namespace

const ToleranceRule* Tolerances::rule_for(const std::string& key,
                                          const std::map<std::string, double>& run) const {
  for (const ToleranceRule& r : rules)
    if (applies(r, key, run)) return &r;
  return nullptr;
}

const ToleranceRule* Tolerances::curve_rule(const std::map<std::string, double>& run) const {
  return rule_for(kCurveKey, run);
}

bool Tolerances::ignored(const std::string& key) const {
  for (const std::string& i : ignore)
    if (key.find(i) != std::string::npos) return true;
  return false;
}

namespace {

[[noreturn]] void bad(const std::string& file, const std::string& key, const std::string& what) {
  throw std::runtime_error(file + ": " + key + ": " + what);
}

double number_of(const YAML::Node& n, const std::string& file, const std::string& key) {
  const std::optional<double> v = n.IsScalar() ? parse_number(n.Scalar()) : std::nullopt;
  if (!v)
    bad(file, key,
        (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a list or map")) +
            " is not a number");
  return *v;
}

void only_keys(const YAML::Node& n, const std::vector<std::string>& valid, const std::string& file,
               const std::string& where) {
  if (!n.IsMap()) bad(file, where.empty() ? "(top level)" : where, "must be a map");
  std::vector<std::string> keys;
  for (const auto& kv : n)
    keys.push_back(kv.first.Scalar());
  std::string message;
  if (const std::string k = unknown_key(keys, valid, &message); !k.empty())
    bad(file, where + k, message);
}

} // namespace

Tolerances load_tolerances(const std::string& path) {
  Tolerances t;
  const YAML::Node n = load_file(path);
  only_keys(n, {"default", "rules", "ignore", "curve_rel_l2"}, path, "");
  const auto tol = [&](const YAML::Node& x, const std::string& where) {
    only_keys(x, {"match", "rel", "abs", "runs_with", "compare"}, path, where + ".");
    Tolerance r{x["rel"] ? number_of(x["rel"], path, where + ".rel") : 0.0,
                x["abs"] ? number_of(x["abs"], path, where + ".abs") : 0.0};
    if (r.rel < 0 || r.abs < 0) bad(path, where, "tolerances must be >= 0");
    return r;
  };
  if (n["default"]) t.fallback = tol(n["default"], "default");
  int i = 0;
  for (const auto& r : n["rules"]) {
    const std::string where = "rules." + std::to_string(i++);
    if (!r["match"] || !r["match"].IsScalar()) bad(path, where + ".match", "missing");
    ToleranceRule rule{r["match"].Scalar(), {}, tol(r, where)};
    if (r["compare"]) {
      const std::string c = r["compare"].IsScalar() ? r["compare"].Scalar() : "";
      if (c != "false" && c != "true")
        bad(path, where + ".compare", "'" + c + "' is not true or false");
      rule.compared = c == "true";
      if (!rule.compared && (r["rel"] || r["abs"]))
        bad(path, where, "compare: false takes no rel or abs");
      if (!rule.compared && !r["runs_with"])
        bad(path, where + ".compare", "false needs runs_with (use ignore: for every run)");
    }
    if (r["runs_with"]) {
      if (!r["runs_with"].IsSequence() || r["runs_with"].size() == 0)
        bad(path, where + ".runs_with", "must be a non-empty list of quantity names");
      for (const auto& q : r["runs_with"]) {
        if (!q.IsScalar()) bad(path, where + ".runs_with", "must be a list of quantity names");
        rule.runs_with.push_back(q.Scalar());
      }
    }
    t.rules.push_back(std::move(rule));
  }
  for (const auto& x : n["ignore"])
    t.ignore.push_back(x.Scalar());
  if (n["curve_rel_l2"]) t.curve_rel_l2 = number_of(n["curve_rel_l2"], path, "curve_rel_l2");
  return t;
}

std::vector<BaselineFile> load_baseline(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": no such baseline folder");
  std::vector<std::string> yamls, curves;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 10 && name.ends_with(".curve.csv"))
      curves.push_back(name);
    else if (e.path().extension() == ".yaml")
      yamls.push_back(e.path().string());
    else
      throw std::runtime_error(e.path().string() + ": not a baseline file (<id>.yaml or "
                                                   "<id>.curve.csv)");
  }
  std::sort(yamls.begin(), yamls.end());
  if (yamls.empty()) throw std::runtime_error(dir + ": no baseline files");
  std::vector<BaselineFile> files;
  for (const std::string& f : yamls) {
    const YAML::Node n = load_file(f);
    only_keys(n, {"solver", "case", "set", "ranks", "status", "build", "quantities"}, f, "");
    for (const char* key : {"solver", "case", "status", "quantities"})
      if (!n[key]) bad(f, key, "missing");
    BaselineFile b;
    b.path = f;
    b.spec.solver = n["solver"].Scalar();
    if (!solver_registry().find(b.spec.solver))
      bad(f, "solver",
          "'" + b.spec.solver + "' is not a solver of " + solver_registry().file +
              " (valid: " + solver_registry().names() + ")");
    b.spec.case_name = n["case"].Scalar();
    if (n["set"]) {
      if (!n["set"].IsMap()) bad(f, "set", "must be a map of key: value");
      for (const auto& kv : n["set"]) {
        if (!kv.second.IsScalar()) bad(f, "set." + kv.first.Scalar(), "must be a single value");
        b.spec.overrides.emplace_back(kv.first.Scalar(), kv.second.Scalar());
      }
    }
    if (n["ranks"]) {
      try {
        b.spec.ranks = parse_ranks(n["ranks"].IsScalar() ? n["ranks"].Scalar() : "a list or map");
      } catch (const std::invalid_argument& e) {
        bad(f, "ranks", e.what());
      }
      if (!solver_registry().at(b.spec.solver).mpi)
        bad(f, "ranks",
            "only a solver with mpi: true in " + solver_registry().file + " runs on MPI ranks (" +
                b.spec.solver + " has not)");
    }
    b.status = n["status"].Scalar();
    b.build = n["build"] ? n["build"].Scalar() : "";
    if (!n["quantities"].IsMap()) bad(f, "quantities", "must be a map of name: number");
    for (const auto& kv : n["quantities"])
      b.quantities[kv.first.Scalar()] = number_of(kv.second, f, "quantities." + kv.first.Scalar());
    const std::string stem = fs::path(f).stem().string();
    if (stem != b.spec.id())
      throw std::runtime_error(f + ": its name is not the id of the run it holds (" + b.spec.id() +
                               ".yaml): the file was renamed, or its solver, case or set edited; "
                               "re-save the baseline (psm_verify baseline save)");
    const std::string curve = dir + "/" + stem + ".curve.csv";
    if (fs::exists(curve)) b.curve = curve;
    files.push_back(std::move(b));
  }
  for (const std::string& c : curves) {
    const std::string stem = c.substr(0, c.size() - 10);
    if (!fs::exists(dir + "/" + stem + ".yaml"))
      throw std::runtime_error(dir + "/" + c + ": a curve without its baseline file " + stem +
                               ".yaml");
  }
  return files;
}

double curve_difference(const std::vector<double>& d_base, const std::vector<double>& f_base,
                        const std::vector<double>& d_now, const std::vector<double>& f_now) {
  if (d_base.empty() || d_now.empty()) return INFINITY;
  const auto strictly_monotone = [](const std::vector<double>& d, double sign) {
    for (size_t i = 1; i < d.size(); ++i)
      if (!(sign * (d[i] - d[i - 1]) > 0.0)) return false;
    return d.size() >= 2;
  };
  const double sign = d_base.back() >= d_base.front() ? 1.0 : -1.0;
  double num = 0, den = 0;
  if (strictly_monotone(d_base, sign) && strictly_monotone(d_now, sign)) {
    // Common axis: displacement (taken increasing). The ends match within a relative 1e-9 of
    // the range (a curve file stored with fewer digits).
    const double slack = 1e-9 * std::abs(d_now.back() - d_now.front());
    for (size_t i = 0; i < d_base.size(); ++i) {
      const double d = sign * d_base[i];
      double f = 0.0;
      if (d < sign * d_now.front() - slack || d > sign * d_now.back() + slack) {
        f = 0.0; // not reached now: the whole baseline force is the difference
      } else {
        size_t k = 1;
        while (k + 1 < d_now.size() && sign * d_now[k] < d)
          ++k;
        const double d0 = sign * d_now[k - 1], d1 = sign * d_now[k];
        const double w = std::clamp((d - d0) / (d1 - d0), 0.0, 1.0);
        f = f_now[k - 1] + w * (f_now[k] - f_now[k - 1]);
      }
      num += (f - f_base[i]) * (f - f_base[i]);
      den += f_base[i] * f_base[i];
    }
    return den > 0 ? std::sqrt(num / den) : std::sqrt(num);
  }
  // Common axis: the sample (event) index.
  if (d_base.size() != d_now.size()) return INFINITY;
  const auto rel_l2 = [](const std::vector<double>& a, const std::vector<double>& b) {
    double n = 0, d = 0;
    for (size_t i = 0; i < a.size(); ++i)
      n += (a[i] - b[i]) * (a[i] - b[i]), d += a[i] * a[i];
    return d > 0 ? std::sqrt(n / d) : std::sqrt(n);
  };
  return std::max(rel_l2(f_base, f_now), rel_l2(d_base, d_now));
}

void save_baseline(const std::string& dir, const std::vector<RunOutcome>& runs,
                   const Tolerances& tol) {
  fs::create_directories(dir);
  for (const RunOutcome& r : runs) {
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << YAML::BeginMap << YAML::Key << "solver" << YAML::Value << r.spec.solver << YAML::Key
        << "case" << YAML::Value << r.spec.case_name << YAML::Key << "set" << YAML::Value
        << YAML::BeginMap;
    for (const auto& [k, v] : r.spec.overrides)
      out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap;
    if (r.spec.ranks > 1) out << YAML::Key << "ranks" << YAML::Value << r.spec.ranks;
    out << YAML::Key << "status" << YAML::Value
        << (r.summary.count("status") ? r.summary.at("status") : "?") << YAML::Key << "build"
        << YAML::Value << (r.summary.count("build") ? r.summary.at("build") : "?") << YAML::Key
        << "quantities" << YAML::Value << YAML::BeginMap;
    for (const auto& [k, v] : r.summary)
      if (const std::optional<double> x = number(r.summary, k); x && !tol.ignored(k))
        out << YAML::Key << k << YAML::Value << *x;
    out << YAML::EndMap << YAML::EndMap;
    io::write_file_atomic(dir + "/" + r.spec.id() + ".yaml", std::string(out.c_str()) + "\n");
    if (fs::exists(r.dir + "/curve.csv"))
      fs::copy_file(r.dir + "/curve.csv", dir + "/" + r.spec.id() + ".curve.csv",
                    fs::copy_options::overwrite_existing);
  }
}

std::vector<Difference> compare_baseline(const std::vector<BaselineFile>& files,
                                         const std::vector<RunOutcome>& runs,
                                         const Tolerances& tol) {
  if (files.size() != runs.size())
    throw std::logic_error("compare_baseline: one outcome per baseline file");
  std::vector<Difference> diffs;
  const auto flag = [&](const std::string& run, const std::string& quantity, std::string note) {
    Difference d;
    d.run = run, d.quantity = quantity, d.regression = true, d.note = std::move(note);
    d.change = INFINITY;
    diffs.push_back(d);
  };
  for (size_t i = 0; i < files.size(); ++i) {
    const BaselineFile& b = files[i];
    const RunOutcome& r = runs[i];
    const std::string id = b.spec.id();
    if (r.spec.id() != id) throw std::logic_error("compare_baseline: outcome of another run");
    const std::string status = r.summary.count("status") ? r.summary.at("status") : "?";
    if (status != b.status) {
      const std::string error = r.summary.count("error") ? ": " + r.summary.at("error") : "";
      flag(id, "status", "status " + b.status + " in " + b.path + ", now " + status + error);
      if (status != "ok") {
        flag(id, "quantities",
             std::to_string(b.quantities.size()) +
                 " quantities not compared: the run did not succeed");
        continue;
      }
    }
    if (b.quantities.empty() && b.status == "ok")
      flag(id, "quantities", b.path + " stores no quantities: nothing to compare");
    for (const auto& [key, base] : b.quantities) {
      if (tol.ignored(key)) {
        flag(id, key, "stored in " + b.path + " but ignored by tolerances.yaml: re-save");
        continue;
      }
      const ToleranceRule* rule = tol.rule_for(key, b.quantities);
      Difference d{id, key, base, 0.0, 0.0, rule ? rule->tolerance : tol.fallback, false, ""};
      const std::optional<double> now = number(r.summary, key);
      if (now && rule && !rule->compared) {
        d.now = *now;
        d.change = NAN; // not counted as compared
        d.note = "not compared (tolerances.yaml: '" + rule->match + "' in these runs)";
      } else if (!now) {
        d.regression = true;
        d.change = INFINITY;
        d.note = "missing now";
      } else {
        d.now = *now;
        const double diff = std::abs(d.now - d.baseline);
        d.change = d.baseline != 0.0 ? diff / std::abs(d.baseline) : diff;
        d.regression = !(diff <= d.tolerance.rel * std::abs(d.baseline) + d.tolerance.abs);
      }
      diffs.push_back(d);
    }
    for (const auto& [key, text] : r.summary)
      if (parse_number(text) && !tol.ignored(key) && !b.quantities.count(key))
        flag(id, key, "reported now (" + text + ") but not stored in " + b.path);
    const std::string curve_now = r.dir + "/curve.csv";
    const bool has_now = fs::exists(curve_now);
    if (b.curve && !has_now) flag(id, "curve", "the baseline stores a curve, the run wrote none");
    if (!b.curve && has_now) flag(id, "curve", "the run wrote a curve the baseline does not store");
    const ToleranceRule* curve_rule = tol.curve_rule(b.quantities);
    if (b.curve && has_now && curve_rule && !curve_rule->compared) {
      diffs.push_back(
          {id,
           kCurveKey,
           0.0,
           0.0,
           NAN,
           {},
           false,
           "not compared (tolerances.yaml: '" + curve_rule->match + "' in these runs)"});
    } else if (b.curve && has_now) {
      const double curve_tol = curve_rule ? curve_rule->tolerance.rel : tol.curve_rel_l2;
      double c = INFINITY;
      std::string note;
      try {
        const io::ForceDisplacement base = io::read_force_displacement(*b.curve);
        const io::ForceDisplacement now = io::read_force_displacement(curve_now);
        c = curve_difference(base.displacement, base.force, now.displacement, now.force);
        if (!std::isfinite(c))
          note = "not comparable (" + std::to_string(base.force.size()) + " points against " +
                 std::to_string(now.force.size()) + ")";
      } catch (const std::exception& e) {
        note = e.what();
      }
      diffs.push_back({id, kCurveKey, 0.0, c, c, {curve_tol, 0.0}, !(c <= curve_tol), note});
    }
  }
  return diffs;
}

std::string format_differences(const std::vector<Difference>& diffs, bool only_changed) {
  std::ostringstream out;
  out.precision(6);
  out << "| run | quantity | baseline | now | change | tolerance (rel, abs) | |\n"
      << "|---|---|---|---|---|---|---|\n";
  int n_reg = 0, n_shown = 0, n_compared = 0, n_not = 0;
  for (const Difference& d : diffs) {
    n_reg += d.regression;
    n_compared += std::isfinite(d.change);
    n_not += !d.regression && std::isnan(d.change);
    if (only_changed && d.change == 0.0 && !d.regression) continue;
    ++n_shown;
    out << "| " << d.run << " | " << d.quantity << " | " << d.baseline << " | " << d.now << " | ";
    if (!d.regression && std::isnan(d.change)) { // not compared by a rule
      out << "- | - | " << d.note << " |\n";
      continue;
    }
    out << d.change << " | " << d.tolerance.rel << ", " << d.tolerance.abs << " | "
        << (d.regression ? "REGRESSION " + d.note : "ok") << " |\n";
  }
  out << "\n"
      << n_compared << " quantities compared, " << n_shown << " shown, " << n_reg << " regressions";
  if (n_not > 0) out << ", " << n_not << " not compared by rule";
  out << "\n";
  return out.str();
}

} // namespace psm::verification
