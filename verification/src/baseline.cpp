#include "verification/src/baseline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "common/io/atomic_file.h"

namespace psm::verify {

namespace fs = std::filesystem;

Tolerance Tolerances::for_key(const std::string& key) const {
  for (const auto& [text, t] : rules)
    if (key.find(text) != std::string::npos) return t;
  return fallback;
}

bool Tolerances::ignored(const std::string& key) const {
  for (const std::string& i : ignore)
    if (key.find(i) != std::string::npos) return true;
  return false;
}

Tolerances load_tolerances(const std::string& path) {
  Tolerances t;
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  const auto tol = [&](const YAML::Node& x) {
    return Tolerance{x["rel"] ? x["rel"].as<double>() : 0.0, x["abs"] ? x["abs"].as<double>() : 0.0};
  };
  if (n["default"]) t.fallback = tol(n["default"]);
  for (const auto& r : n["rules"]) t.rules.emplace_back(r["match"].Scalar(), tol(r));
  for (const auto& i : n["ignore"]) t.ignore.push_back(i.Scalar());
  if (n["curve_rel_l2"]) t.curve_rel_l2 = n["curve_rel_l2"].as<double>();
  return t;
}

namespace {

std::vector<std::pair<double, double>> read_curve(const std::string& path) {
  std::vector<std::pair<double, double>> c;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: displacement,force,...
  while (std::getline(in, line)) {
    double d = 0, f = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &d, &f) == 2) c.emplace_back(d, f);
  }
  return c;
}

/// Force of `now` at the baseline's displacements (linear interpolation), relative L2 difference.
double curve_difference(const std::vector<std::pair<double, double>>& base,
                        const std::vector<std::pair<double, double>>& now) {
  if (base.empty() || now.size() < 2) return INFINITY;
  double num = 0, den = 0;
  for (const auto& [d, f] : base) {
    size_t k = 1;
    while (k + 1 < now.size() && now[k].first < d) ++k;
    const auto& [d0, f0] = now[k - 1];
    const auto& [d1, f1] = now[k];
    const double w = d1 != d0 ? std::clamp((d - d0) / (d1 - d0), 0.0, 1.0) : 0.0;
    const double fi = f0 + w * (f1 - f0);
    num += (fi - f) * (fi - f);
    den += f * f;
  }
  return den > 0 ? std::sqrt(num / den) : std::sqrt(num);
}

}  // namespace

void save_baseline(const std::string& dir, const std::vector<RunOutcome>& runs,
                   const Tolerances& tol) {
  fs::create_directories(dir);
  for (const RunOutcome& r : runs) {
    YAML::Emitter out;
    out.SetDoublePrecision(17);
    out << YAML::BeginMap << YAML::Key << "solver" << YAML::Value << r.spec.solver << YAML::Key
        << "case" << YAML::Value << r.spec.case_name << YAML::Key << "set" << YAML::Value
        << YAML::BeginMap;
    for (const auto& [k, v] : r.spec.overrides) out << YAML::Key << k << YAML::Value << v;
    out << YAML::EndMap << YAML::Key << "status" << YAML::Value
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

std::vector<RunSpec> baseline_runs(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<RunSpec> specs;
  for (const std::string& f : files) {
    const YAML::Node n = YAML::LoadFile(f);
    RunSpec s{n["solver"].Scalar(), n["case"].Scalar(), {}};
    for (const auto& kv : n["set"]) s.overrides.emplace_back(kv.first.Scalar(), kv.second.Scalar());
    specs.push_back(s);
  }
  if (specs.empty()) throw std::runtime_error(dir + ": no baseline files");
  return specs;
}

std::vector<Difference> compare_baseline(const std::string& dir,
                                         const std::vector<RunOutcome>& runs,
                                         const Tolerances& tol) {
  std::vector<Difference> diffs;
  for (const RunOutcome& r : runs) {
    const std::string file = dir + "/" + r.spec.id() + ".yaml";
    if (!fs::exists(file)) continue;
    const YAML::Node base = YAML::LoadFile(file);
    for (const auto& kv : base["quantities"]) {
      const std::string key = kv.first.Scalar();
      if (tol.ignored(key)) continue;
      Difference d{r.spec.id(), key, kv.second.as<double>(), 0.0, 0.0, tol.for_key(key), false, ""};
      const std::optional<double> now = number(r.summary, key);
      if (!now) {
        d.regression = true;
        d.note = "missing now (status " + (r.summary.count("status") ? r.summary.at("status") : "?") + ")";
      } else {
        d.now = *now;
        const double diff = std::abs(d.now - d.baseline);
        d.change = d.baseline != 0.0 ? diff / std::abs(d.baseline) : diff;
        d.regression = !(diff <= d.tolerance.rel * std::abs(d.baseline) + d.tolerance.abs);
      }
      diffs.push_back(d);
    }
    const std::string curve = dir + "/" + r.spec.id() + ".curve.csv";
    if (fs::exists(curve)) {
      const double c = curve_difference(read_curve(curve), read_curve(r.dir + "/curve.csv"));
      Difference d{r.spec.id(), "curve (relative L2)", 0.0, c, c, {tol.curve_rel_l2, 0.0},
                   !(c <= tol.curve_rel_l2), ""};
      diffs.push_back(d);
    }
  }
  return diffs;
}

std::string format_differences(const std::vector<Difference>& diffs, bool only_changed) {
  std::ostringstream out;
  out.precision(6);
  out << "| run | quantity | baseline | now | change | tolerance (rel, abs) | |\n"
      << "|---|---|---|---|---|---|---|\n";
  int n_reg = 0, n_shown = 0;
  for (const Difference& d : diffs) {
    n_reg += d.regression;
    if (only_changed && d.change == 0.0 && !d.regression) continue;
    ++n_shown;
    out << "| " << d.run << " | " << d.quantity << " | " << d.baseline << " | " << d.now << " | "
        << d.change << " | " << d.tolerance.rel << ", " << d.tolerance.abs << " | "
        << (d.regression ? "REGRESSION " + d.note : "ok") << " |\n";
  }
  out << "\n" << diffs.size() << " quantities compared, " << n_shown << " shown, " << n_reg
      << " regressions\n";
  return out.str();
}

}  // namespace psm::verify
