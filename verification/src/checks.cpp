#include "verification/src/checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace psm::verify {

std::string RunSpec::id() const {
  std::string s = solver + "__" + case_name;
  for (const auto& [k, v] : overrides) s += "__" + k + "-" + v;
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& check, const std::string& key,
                       const std::string& problem) {
  throw std::runtime_error(file + ": check '" + check + "': " + key + ": " + problem);
}

double real(const YAML::Node& n, const std::string& file, const std::string& check,
            const std::string& key) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(file, check, key, "not a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(file, check, key, "'" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "' is not a number");
  }
}

std::vector<std::pair<std::string, std::string>> overrides_of(const YAML::Node& n) {
  std::vector<std::pair<std::string, std::string>> o;
  if (n)
    for (const auto& kv : n) o.emplace_back(kv.first.Scalar(), kv.second.Scalar());
  return o;
}

RunSpec run_of(const YAML::Node& n, const std::string& file, const std::string& check) {
  RunSpec r;
  if (!n["case"]) fail(file, check, "case", "missing");
  r.case_name = n["case"].Scalar();
  r.solver = n["solver"] ? n["solver"].Scalar() : "psm";
  if (r.solver != "psm" && r.solver != "psm_fem")
    fail(file, check, "solver", "'" + r.solver + "' is not a solver (valid: psm, psm_fem)");
  r.overrides = overrides_of(n["set"]);
  return r;
}

const std::vector<std::string> kCheckKeys = {"id",       "requirement", "label",  "source",
                                             "case",     "solver",      "set",    "for_each",
                                             "quantity", "expect",      "timeout"};
const std::vector<std::string> kExpectKeys = {"at_most", "at_least", "near", "rel_tol", "abs_tol", "fails_with",
                                              "greater_than", "less_than", "reference",
                                              "reference_quantity"};

void check_keys(const YAML::Node& n, const std::vector<std::string>& valid, const std::string& file,
                const std::string& check, const std::string& where) {
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    bool ok = false;
    for (const std::string& v : valid) ok = ok || v == k;
    if (!ok) {
      std::string list;
      for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
      fail(file, check, where + k, "unknown key (valid: " + list + ")");
    }
  }
}

}  // namespace

std::vector<Check> load_checks(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!root["checks"] || !root["checks"].IsSequence())
    throw std::runtime_error(path + ": needs a list 'checks'");
  std::vector<Check> checks;
  for (const auto& n : root["checks"]) {
    Check c;
    c.id = n["id"] ? n["id"].Scalar() : "";
    if (c.id.empty()) fail(path, "?", "id", "missing");
    for (const Check& other : checks)
      if (other.id == c.id) fail(path, c.id, "id", "used twice");
    check_keys(n, kCheckKeys, path, c.id, "");
    for (const char* key : {"requirement", "label", "source", "quantity"})
      if (!n[key] || n[key].Scalar().empty()) fail(path, c.id, key, "missing");
    c.requirement = n["requirement"].Scalar();
    if (c.requirement.find("shall") == std::string::npos)
      fail(path, c.id, "requirement", "must say what the code shall do");
    c.label = n["label"].Scalar();
    if (c.label != "quick" && c.label != "full")
      fail(path, c.id, "label", "'" + c.label + "' (valid: quick, full)");
    c.source = n["source"].Scalar();
    c.quantity = n["quantity"].Scalar();
    if (n["timeout"]) c.timeout_seconds = real(n["timeout"], path, c.id, "timeout");
    const RunSpec base = run_of(n, path, c.id);
    if (n["for_each"]) {
      // One axis: key -> list of values; one run per value.
      if (!n["for_each"].IsMap() || n["for_each"].size() != 1)
        fail(path, c.id, "for_each", "must be a map with one key and a list of values");
      const auto axis = *n["for_each"].begin();
      for (const auto& v : axis.second) {
        RunSpec r = base;
        r.overrides.emplace_back(axis.first.Scalar(), v.Scalar());
        c.runs.push_back(r);
      }
    } else {
      c.runs.push_back(base);
    }
    const YAML::Node e = n["expect"];
    if (!e || !e.IsMap()) fail(path, c.id, "expect", "missing");
    check_keys(e, kExpectKeys, path, c.id, "expect.");
    Expectation& x = c.expect;
    if (e["reference"]) {
      x.reference = run_of(e["reference"], path, c.id);
      x.reference_quantity = e["reference_quantity"] ? e["reference_quantity"].Scalar() : c.quantity;
    }
    if (x.reference)
      for (const RunSpec& run : c.runs) {
        RunSpec ref = *x.reference;
        if (n["for_each"]) ref.overrides.push_back(run.overrides.back());  // the same variant
        c.references.push_back(ref);
      }
    if (e["rel_tol"]) x.rel_tol = real(e["rel_tol"], path, c.id, "expect.rel_tol");
    if (e["abs_tol"]) x.abs_tol = real(e["abs_tol"], path, c.id, "expect.abs_tol");
    if (e["at_most"]) x.kind = Expectation::Kind::at_most, x.value = real(e["at_most"], path, c.id, "expect.at_most");
    else if (e["at_least"]) x.kind = Expectation::Kind::at_least, x.value = real(e["at_least"], path, c.id, "expect.at_least");
    else if (e["near"]) {
      x.kind = Expectation::Kind::near;
      if (e["near"].Scalar() != "reference") x.value = real(e["near"], path, c.id, "expect.near");
      else if (!x.reference) fail(path, c.id, "expect.near", "'reference' needs expect.reference");
      if (x.rel_tol <= 0.0 && x.abs_tol <= 0.0)
        fail(path, c.id, "expect", "near needs rel_tol or abs_tol > 0");
    } else if (e["greater_than"] || e["less_than"]) {
      x.kind = e["greater_than"] ? Expectation::Kind::greater_than_reference
                                 : Expectation::Kind::less_than_reference;
      if (!x.reference) fail(path, c.id, "expect.reference", "missing (greater_than/less_than)");
      x.value = real(e["greater_than"] ? e["greater_than"] : e["less_than"], path, c.id,
                     "expect.greater_than/less_than (a factor)");
    } else if (e["fails_with"]) {
      x.kind = Expectation::Kind::fails_with;
      x.text = e["fails_with"].Scalar();
      if (x.text.empty()) fail(path, c.id, "expect.fails_with", "needs the text of the error");
    } else {
      fail(path, c.id, "expect",
           "needs one of at_most, at_least, near, greater_than, less_than, fails_with");
    }
    checks.push_back(std::move(c));
  }
  return checks;
}

Summary read_summary(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path);  // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!n.IsMap()) throw std::runtime_error(path + ": not a flat JSON object");
  Summary s;
  for (const auto& kv : n) s[kv.first.Scalar()] = kv.second.IsScalar() ? kv.second.Scalar() : "";
  return s;
}

std::optional<double> number(const Summary& s, const std::string& key) {
  const auto it = s.find(key);
  if (it == s.end()) return std::nullopt;
  try {
    size_t used = 0;
    const double v = std::stod(it->second, &used);
    if (used != it->second.size()) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

Verdict judge(const Check& check, const std::vector<Summary>& runs,
              const std::vector<Summary>& references) {
  Verdict v;
  v.passed = true;
  std::ostringstream out;
  out.precision(6);
  const Expectation& x = check.expect;
  for (size_t i = 0; i < runs.size(); ++i) {
    std::optional<double> ref_value;
    if (x.reference) {
      ref_value = i < references.size() ? number(references[i], x.reference_quantity) : std::nullopt;
      if (!ref_value) {
        v.passed = false;
        out << "reference run " << (i < check.references.size() ? check.references[i].id() : "?")
            << ": no number '" << x.reference_quantity << "'\n";
      }
    }
    if (x.kind == Expectation::Kind::fails_with) {
      const auto status = runs[i].find("status");
      const auto error = runs[i].find("error");
      const bool failed = status != runs[i].end() && status->second == "failed";
      const bool ok = failed && error != runs[i].end() &&
                      error->second.find(x.text) != std::string::npos;
      out << check.runs[i].id() << ": status " << (status == runs[i].end() ? "?" : status->second)
          << ", expected to fail with '" << x.text << "'"
          << (error == runs[i].end() ? "" : ": " + error->second) << (ok ? "  ok" : "  FAILED")
          << "\n";
      v.passed = v.passed && ok;
      continue;
    }
    const std::optional<double> value = number(runs[i], check.quantity);
    out << check.runs[i].id() << ": " << check.quantity << " = ";
    if (!value) {
      const auto status = runs[i].find("status");
      const auto error = runs[i].find("error");
      out << "missing (status " << (status == runs[i].end() ? "?" : status->second)
          << (error == runs[i].end() ? "" : ", " + error->second) << ")\n";
      v.passed = false;
      continue;
    }
    bool ok = false;
    out << *value;
    switch (x.kind) {
    case Expectation::Kind::at_most: ok = *value <= x.value; out << " <= " << x.value; break;
    case Expectation::Kind::at_least: ok = *value >= x.value; out << " >= " << x.value; break;
    case Expectation::Kind::near: {
      const double target = ref_value ? *ref_value : x.value;
      ok = std::abs(*value - target) <= x.rel_tol * std::abs(target) + x.abs_tol;
      out << " ~ " << target << " (rel_tol " << x.rel_tol << ", abs_tol " << x.abs_tol
          << "; off by " << (target != 0 ? std::abs(*value - target) / std::abs(target) : 0.0)
          << " relative)";
      break;
    }
    case Expectation::Kind::greater_than_reference:
      ok = ref_value && *value > x.value * *ref_value;
      out << " > " << x.value << " x " << (ref_value ? *ref_value : NAN);
      break;
    case Expectation::Kind::less_than_reference:
      ok = ref_value && *value < x.value * *ref_value;
      out << " < " << x.value << " x " << (ref_value ? *ref_value : NAN);
      break;
    case Expectation::Kind::fails_with: break;
    }
    out << (ok ? "  ok" : "  FAILED") << "\n";
    v.passed = v.passed && ok;
  }
  v.detail = out.str();
  return v;
}

}  // namespace psm::verify
