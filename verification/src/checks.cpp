#include "verification/src/checks.h"

#include "verification/src/solvers.h"
#include "verification/src/yaml_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace psm::verification {

std::string RunSpec::id() const {
  std::string s = solver + "__" + case_name;
  for (const auto& [k, v] : overrides)
    s += "__" + k + "-" + v;
  if (ranks > 1) s += "__ranks-" + std::to_string(ranks); // a serial run keeps its id
  if (repetition > 0) s += "__rep-" + std::to_string(repetition);
  for (char& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
  return s;
}

std::vector<std::string> Check::solvers() const {
  std::vector<std::string> out;
  for (const std::vector<RunSpec>* list : {&runs, &references})
    for (const RunSpec& r : *list)
      if (std::find(out.begin(), out.end(), r.solver) == out.end()) out.push_back(r.solver);
  return out;
}

int parse_ranks(const std::string& text) {
  const std::optional<double> v = parse_number(text);
  if (!v || *v != std::floor(*v) || *v < 1 || *v > kMaxRanks)
    throw std::invalid_argument("'" + text + "' (valid: a whole number from 1 to " +
                                std::to_string(kMaxRanks) + ")");
  return static_cast<int>(*v);
}

std::optional<double> parse_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

std::string unknown_key(const std::vector<std::string>& keys, const std::vector<std::string>& valid,
                        std::string* message) {
  for (const std::string& k : keys) {
    if (std::find(valid.begin(), valid.end(), k) != valid.end()) continue;
    std::string list;
    for (const std::string& v : valid)
      list += (list.empty() ? "" : ", ") + v;
    *message = "unknown key (valid: " + list + ")";
    return k;
  }
  return "";
}

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& check, const std::string& key,
                       const std::string& problem) {
  throw std::runtime_error(file + ": check '" + check + "': " + key + ": " + problem);
}

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  return "nothing";
}

double real(const YAML::Node& n, const std::string& file, const std::string& check,
            const std::string& key) {
  if (!n.IsScalar()) fail(file, check, key, describe(n) + " is not a number");
  const std::optional<double> v = parse_number(n.Scalar());
  if (!v) fail(file, check, key, "'" + n.Scalar() + "' is not a number");
  if (!std::isfinite(*v)) fail(file, check, key, "'" + n.Scalar() + "' is not a finite number");
  return *v;
}

std::string text(const YAML::Node& n, const std::string& file, const std::string& check,
                 const std::string& key) {
  if (!n.IsScalar()) fail(file, check, key, "expected text, got " + describe(n));
  return n.Scalar();
}

void check_keys(const YAML::Node& n, const std::vector<std::string>& valid, const std::string& file,
                const std::string& check, const std::string& where) {
  std::vector<std::string> keys;
  for (const auto& kv : n)
    keys.push_back(kv.first.Scalar());
  std::string message;
  if (const std::string k = unknown_key(keys, valid, &message); !k.empty())
    fail(file, check, where + k, message);
}

std::vector<std::pair<std::string, std::string>> overrides_of(const YAML::Node& n,
                                                              const std::string& file,
                                                              const std::string& check,
                                                              const std::string& key) {
  std::vector<std::pair<std::string, std::string>> o;
  if (!n) return o;
  if (!n.IsMap()) fail(file, check, key, "must be a map of key: value, got " + describe(n));
  for (const auto& kv : n) {
    const std::string k = kv.first.Scalar();
    if (!kv.second.IsScalar())
      fail(file, check, key + "." + k, "must be a single value, got " + describe(kv.second));
    o.emplace_back(k, kv.second.Scalar());
  }
  return o;
}

const std::vector<std::string> kRunKeys = {"case", "solver", "set", "ranks"};

RunSpec run_of(const YAML::Node& n, const std::string& file, const std::string& check,
               const std::string& where) {
  RunSpec r;
  if (!n["case"]) fail(file, check, where + "case", "missing");
  r.case_name = text(n["case"], file, check, where + "case");
  r.solver = n["solver"] ? text(n["solver"], file, check, where + "solver") : "psm";
  if (!solver_registry().find(r.solver))
    fail(file, check, where + "solver",
         "'" + r.solver + "' is not a solver of " + solver_registry().file +
             " (valid: " + solver_registry().names() + ")");
  r.overrides = overrides_of(n["set"], file, check, where + "set");
  if (n["ranks"]) {
    const std::string v = text(n["ranks"], file, check, where + "ranks");
    try {
      r.ranks = parse_ranks(v);
    } catch (const std::invalid_argument& e) {
      fail(file, check, where + "ranks", e.what());
    }
    if (!solver_registry().at(r.solver).mpi)
      fail(file, check, where + "ranks",
           "only a solver with mpi: true in " + solver_registry().file + " runs on MPI ranks (" +
               r.solver + " has not)");
  }
  return r;
}

const std::vector<std::string> kCheckKeys = {"id",       "requirement", "label",  "source",
                                             "case",     "solver",      "set",    "ranks",
                                             "for_each", "quantity",    "expect", "timeout"};
/// The comparisons; a check has exactly one.
const std::vector<std::string> kComparisons = {"at_most",      "at_least",  "between",    "near",
                                               "greater_than", "less_than", "fails_with", "rate"};
const std::vector<std::string> kExpectKeys = {
    "at_most",    "at_least", "between", "near",    "greater_than", "less_than",
    "fails_with", "rate",     "rel_tol", "abs_tol", "reference",    "reference_quantity"};

Expectation expectation_of(const YAML::Node& e, const std::string& file, const std::string& id,
                           const std::string& quantity) {
  if (!e || !e.IsMap()) fail(file, id, "expect", "missing (a map with one comparison)");
  check_keys(e, kExpectKeys, file, id, "expect.");
  std::vector<std::string> given;
  for (const std::string& k : kComparisons)
    if (e[k]) given.push_back(k);
  if (given.empty())
    fail(file, id, "expect",
         "needs one of at_most, at_least, between, near, greater_than, "
         "less_than, fails_with");
  if (given.size() > 1)
    fail(file, id, "expect",
         "more than one comparison (" + given[0] + ", " + given[1] +
             "): a check makes one; for a range use between: [lo, hi]");
  const std::string kind = given[0];
  Expectation x;
  if (e["reference"]) {
    if (!e["reference"].IsMap())
      fail(file, id, "expect.reference",
           "must be a run, a map {case: ..., solver: ..., set: {...}}; got " +
               describe(e["reference"]));
    check_keys(e["reference"], kRunKeys, file, id, "expect.reference.");
    x.reference = run_of(e["reference"], file, id, "expect.reference.");
  }
  if (e["reference_quantity"] && !x.reference)
    fail(file, id, "expect.reference_quantity", "given without expect.reference");
  x.reference_quantity = e["reference_quantity"]
                             ? text(e["reference_quantity"], file, id, "expect.reference_quantity")
                             : quantity;
  const bool tolerances = e["rel_tol"] || e["abs_tol"];
  if (tolerances && kind != "near")
    fail(file, id, e["rel_tol"] ? "expect.rel_tol" : "expect.abs_tol",
         "only applies to near, not to " + kind);
  if (e["rel_tol"]) x.rel_tol = real(e["rel_tol"], file, id, "expect.rel_tol");
  if (e["abs_tol"]) x.abs_tol = real(e["abs_tol"], file, id, "expect.abs_tol");
  if (x.rel_tol < 0.0 || x.abs_tol < 0.0) fail(file, id, "expect", "tolerances must be >= 0");
  const bool needs_reference = kind == "greater_than" || kind == "less_than";
  const bool may_reference = needs_reference || kind == "near" || kind == "rate";
  if (x.reference && !may_reference)
    fail(file, id, "expect.reference",
         "not used by " + kind + " (only near, greater_than, less_than)");
  if (kind == "at_most" || kind == "at_least") {
    x.kind = kind == "at_most" ? Expectation::Kind::at_most : Expectation::Kind::at_least;
    x.value = real(e[kind], file, id, "expect." + kind);
  } else if (kind == "between") {
    const YAML::Node b = e["between"];
    if (!b.IsSequence() || b.size() != 2)
      fail(file, id, "expect.between", "must be a list [lo, hi], got " + describe(b));
    x.kind = Expectation::Kind::between;
    x.value = real(b[0], file, id, "expect.between.0");
    x.upper = real(b[1], file, id, "expect.between.1");
    if (!(x.value < x.upper))
      fail(file, id, "expect.between",
           "lo must be below hi (got [" + b[0].Scalar() + ", " + b[1].Scalar() + "])");
  } else if (kind == "rate") {
    const YAML::Node b = e["rate"];
    if (!b.IsSequence() || b.size() != 2)
      fail(file, id, "expect.rate", "must be a list [lo, hi] of orders, got " + describe(b));
    x.kind = Expectation::Kind::rate;
    x.value = real(b[0], file, id, "expect.rate.0");
    x.upper = real(b[1], file, id, "expect.rate.1");
    if (!(x.value < x.upper))
      fail(file, id, "expect.rate",
           "lo must be below hi (got [" + b[0].Scalar() + ", " + b[1].Scalar() + "])");
  } else if (kind == "near") {
    x.kind = Expectation::Kind::near;
    if (e["near"].IsScalar() && e["near"].Scalar() == "reference") {
      if (!x.reference) fail(file, id, "expect.near", "'reference' needs expect.reference");
    } else {
      if (x.reference) fail(file, id, "expect.near", "a value and a reference: give one");
      x.value = real(e["near"], file, id, "expect.near");
    }
    if (x.rel_tol <= 0.0 && x.abs_tol <= 0.0)
      fail(file, id, "expect", "near needs rel_tol or abs_tol > 0");
  } else if (needs_reference) {
    x.kind = kind == "greater_than" ? Expectation::Kind::greater_than_reference
                                    : Expectation::Kind::less_than_reference;
    if (!x.reference)
      fail(file, id, "expect.reference", "missing (" + kind + " needs a reference)");
    x.value = real(e[kind], file, id, "expect." + kind + " (a factor)");
    if (!(x.value > 0.0)) fail(file, id, "expect." + kind, "the factor must be > 0");
  } else {
    x.kind = Expectation::Kind::fails_with;
    x.text = text(e["fails_with"], file, id, "expect.fails_with");
    if (x.text.empty()) fail(file, id, "expect.fails_with", "needs the text of the error");
  }
  return x;
}

} // namespace

std::vector<Check> load_checks(const std::string& path) {
  const YAML::Node items = load_list(path, "checks");
  std::vector<Check> checks;
  for (const auto& n : items) {
    Check c;
    c.id = n["id"] && n["id"].IsScalar() ? n["id"].Scalar() : "";
    if (c.id.empty()) fail(path, "?", "id", "missing");
    for (const Check& other : checks)
      if (other.id == c.id) fail(path, c.id, "id", "used twice");
    check_keys(n, kCheckKeys, path, c.id, "");
    for (const char* key : {"requirement", "label", "source", "quantity"})
      if (!n[key] || !n[key].IsScalar() || n[key].Scalar().empty())
        fail(path, c.id, key, "missing");
    c.requirement = n["requirement"].Scalar();
    if (c.requirement.find("shall") == std::string::npos)
      fail(path, c.id, "requirement", "must say what the code shall do");
    c.label = n["label"].Scalar();
    if (c.label != "quick" && c.label != "full")
      fail(path, c.id, "label", "'" + c.label + "' (valid: quick, full)");
    c.source = n["source"].Scalar();
    c.quantity = n["quantity"].Scalar();
    if (n["timeout"]) {
      c.timeout_seconds = real(n["timeout"], path, c.id, "timeout");
      if (!(c.timeout_seconds > 0.0)) fail(path, c.id, "timeout", "must be > 0 seconds");
    }
    const RunSpec base = run_of(n, path, c.id, "");
    if (n["for_each"]) {
      c.axis = n["for_each"].IsMap() && n["for_each"].size() == 1
                   ? n["for_each"].begin()->first.Scalar()
                   : "";
      // One axis: key -> list of values; one run per value.
      const YAML::Node fe = n["for_each"];
      if (!fe.IsMap() || fe.size() != 1 || !fe.begin()->second.IsSequence() ||
          fe.begin()->second.size() == 0)
        fail(path, c.id, "for_each", "must be a map with one key and a non-empty list of values");
      const auto axis = *fe.begin();
      for (const auto& v : axis.second) {
        if (!v.IsScalar())
          fail(path, c.id, "for_each." + axis.first.Scalar(), "values must be single values");
        RunSpec r = base;
        r.overrides.emplace_back(axis.first.Scalar(), v.Scalar());
        c.runs.push_back(r);
        if (const std::optional<double> x = parse_number(v.Scalar())) c.axis_values.push_back(*x);
      }
    } else {
      c.runs.push_back(base);
    }
    c.expect = expectation_of(n["expect"], path, c.id, c.quantity);
    if (c.expect.kind == Expectation::Kind::rate) {
      if (c.runs.size() < 2 || c.axis_values.size() != c.runs.size())
        fail(path, c.id, "for_each",
             "a rate needs for_each over at least two numbers (the spacings or sizes it is "
             "measured against)");
      for (size_t i = 0; i < c.axis_values.size(); ++i)
        if (!(c.axis_values[i] > 0.0) || (i > 0 && c.axis_values[i] == c.axis_values[i - 1]))
          fail(path, c.id, "for_each." + c.axis, "a rate needs distinct positive values");
    }
    if (c.expect.reference)
      for (const RunSpec& run : c.runs) {
        RunSpec ref = *c.expect.reference;
        if (n["for_each"]) ref.overrides.push_back(run.overrides.back()); // the same variant
        c.references.push_back(ref);
      }
    checks.push_back(std::move(c));
  }
  return checks;
}

RunSummary read_summary(const std::string& path) {
  YAML::Node n;
  try {
    n = YAML::LoadFile(path); // JSON is YAML
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!n.IsMap()) throw std::runtime_error(path + ": not a flat JSON object");
  RunSummary s;
  for (const auto& kv : n)
    s[kv.first.Scalar()] = kv.second.IsScalar() ? kv.second.Scalar() : "";
  return s;
}

std::optional<double> number(const RunSummary& s, const std::string& key) {
  const auto it = s.find(key);
  if (it == s.end()) return std::nullopt;
  return parse_number(it->second);
}

namespace {
std::string field(const RunSummary& s, const std::string& key) {
  const auto it = s.find(key);
  return it == s.end() ? "?" : it->second;
}
} // namespace

namespace {
/// The observed orders p_i = ln(e_i-1 / e_i) / ln(h_i-1 / h_i) of the errors e (the quantity, or
/// its relative gap to the reference run) over the axis values h.
void judge_rate(const Check& check, const std::vector<RunSummary>& runs,
                const std::vector<RunSummary>& references, Verdict& v, std::ostringstream& out) {
  const Expectation& x = check.expect;
  std::vector<double> e(runs.size(), NAN);
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::optional<double> value = number(runs[i], check.quantity);
    std::optional<double> ref;
    if (x.reference && i < references.size()) ref = number(references[i], x.reference_quantity);
    if (value && (!x.reference || (ref && *ref != 0.0)))
      e[i] = x.reference ? std::abs(*value - *ref) / std::abs(*ref) : *value;
    out << check.runs[i].id() << ": " << check.axis << " = " << check.axis_values[i] << ", "
        << (x.reference ? std::string("gap to the reference") : check.quantity) << " = ";
    if (!(e[i] > 0.0) || !std::isfinite(e[i])) {
      out << (std::isnan(e[i]) ? "missing (status " + field(runs[i], "status") + ")"
                               : std::string("not > 0"))
          << "  FAILED\n";
      v.passed = false;
      continue;
    }
    out << e[i];
    if (i > 0 && e[i - 1] > 0.0 && std::isfinite(e[i - 1])) {
      const double p =
          std::log(e[i - 1] / e[i]) / std::log(check.axis_values[i - 1] / check.axis_values[i]);
      const bool ok = x.value <= p && p <= x.upper;
      out << ", observed order " << p << " in [" << x.value << ", " << x.upper << "]"
          << (ok ? "  ok" : "  FAILED");
      v.passed = v.passed && ok;
    }
    out << "\n";
  }
}
} // namespace

Verdict judge(const Check& check, const std::vector<RunSummary>& runs,
              const std::vector<RunSummary>& references) {
  Verdict v;
  v.passed = !runs.empty() && runs.size() == check.runs.size();
  std::ostringstream out;
  out.precision(6);
  if (!v.passed) out << "no run to judge (" << runs.size() << " of " << check.runs.size() << ")\n";
  const Expectation& x = check.expect;
  if (x.kind == Expectation::Kind::rate && v.passed) {
    judge_rate(check, runs, references, v, out);
    v.detail = out.str();
    return v;
  }
  for (size_t i = 0; i < runs.size() && i < check.runs.size(); ++i) {
    std::optional<double> ref_value;
    if (x.reference) {
      ref_value =
          i < references.size() ? number(references[i], x.reference_quantity) : std::nullopt;
      if (!ref_value) {
        v.passed = false;
        out << "reference run " << (i < check.references.size() ? check.references[i].id() : "?")
            << ": no number '" << x.reference_quantity << "' (status "
            << (i < references.size() ? field(references[i], "status") : "?") << ")\n";
      }
    }
    if (x.kind == Expectation::Kind::fails_with) {
      const std::string status = field(runs[i], "status"), error = field(runs[i], "error");
      const bool ok = status == "failed" && error.find(x.text) != std::string::npos;
      out << check.runs[i].id() << ": status " << status << ", expected to fail with '" << x.text
          << "'" << (error == "?" ? "" : ": " + error) << (ok ? "  ok" : "  FAILED") << "\n";
      v.passed = v.passed && ok;
      continue;
    }
    const std::optional<double> value = number(runs[i], check.quantity);
    out << check.runs[i].id() << ": " << check.quantity << " = ";
    if (!value || !std::isfinite(*value)) {
      const std::string error = field(runs[i], "error");
      out << (value ? "not finite" : "missing") << " (status " << field(runs[i], "status")
          << (error == "?" ? "" : ", " + error) << ")\n";
      v.passed = false;
      continue;
    }
    bool ok = false;
    out << *value;
    switch (x.kind) {
    case Expectation::Kind::at_most:
      ok = *value <= x.value;
      out << " <= " << x.value;
      break;
    case Expectation::Kind::at_least:
      ok = *value >= x.value;
      out << " >= " << x.value;
      break;
    case Expectation::Kind::between:
      ok = x.value <= *value && *value <= x.upper;
      out << " in [" << x.value << ", " << x.upper << "]";
      break;
    case Expectation::Kind::near: {
      const double target = x.reference ? (ref_value ? *ref_value : NAN) : x.value;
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
    case Expectation::Kind::fails_with:
    case Expectation::Kind::rate:
      break;
    }
    out << (ok ? "  ok" : "  FAILED") << "\n";
    v.passed = v.passed && ok;
  }
  v.detail = out.str();
  return v;
}

} // namespace psm::verification
