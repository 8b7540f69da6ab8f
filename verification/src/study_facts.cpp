#include "verification/src/study_facts.h"

#include "verification/src/checks.h"
#include "verification/src/study_derived.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

namespace psm::verification {

namespace {

bool ok(const RunOutcome& r) {
  return r.summary.count("status") && r.summary.at("status") == "ok";
}

std::string fmt(const std::string& format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format.c_str(), v);
  return buf;
}

/// The runs a fact reduces over: ok, of its line, of the group's `per` value.
std::vector<size_t> runs_of(const Study& s, const std::vector<RunOutcome>& out, const FactSpec& f,
                            const std::string& per_value) {
  std::vector<size_t> r;
  for (size_t i = 0; i < s.runs.size() && i < out.size(); ++i)
    if (ok(out[i]) && (f.line.empty() || s.run_lines[i] == f.line) &&
        (f.per.empty() || run_key(s, i, f.per) == per_value))
      r.push_back(i);
  return r;
}

FactValue reduce_runs(const Study& s, const std::vector<RunOutcome>& out, const FactSpec& f,
                      const std::vector<size_t>& runs) {
  FactValue v;
  const auto set = [&](double x) {
    v.value = x * f.scale, v.has_value = true, v.text = fmt(f.format, v.value);
  };
  if (f.reduce == "tally") {
    std::vector<std::pair<std::string, int>> n;
    for (size_t i : runs) {
      if (!out[i].summary.count(f.quantity)) continue;
      const std::string& t = out[i].summary.at(f.quantity);
      auto it = std::find_if(n.begin(), n.end(), [&](const auto& p) { return p.first == t; });
      if (it == n.end())
        n.emplace_back(t, 1);
      else
        ++it->second;
    }
    for (size_t k = 0; k < n.size(); ++k)
      v.text += (k ? ", " : "") + std::to_string(n[k].second) + " × " + n[k].first;
    if (n.empty()) v.text = "no run";
    return v;
  }
  if (f.reduce == "max" || f.reduce == "min" || f.reduce == "max_abs") {
    double best = 0.0;
    for (size_t i : runs) {
      const std::optional<double> q = number(out[i].summary, f.quantity);
      if (!q) continue;
      const double x = f.reduce == "max_abs" ? std::abs(*q) : *q;
      if (v.run.empty() || (f.reduce == "min" ? x < best : x > best))
        best = x, v.run = s.runs[i].id();
    }
    if (v.run.empty())
      v.text = "no run";
    else
      set(best);
    return v;
  }
  // Along an axis: (axis value, quantity) of repetition 0, in the runs' (declared) order.
  std::vector<std::pair<double, double>> p;
  for (size_t i : runs) {
    if (s.runs[i].repetition != 0) continue;
    const std::optional<double> a = parse_number(run_key(s, i, f.along));
    const std::optional<double> q = number(out[i].summary, f.quantity);
    if (a && q) p.emplace_back(*a, *q);
  }
  if (p.size() < 2) {
    v.text = "no run";
    return v;
  }
  const auto [a0, q0] = p.front();
  const auto [an, qn] = p.back();
  if (f.reduce == "order") {
    if (q0 > 0.0 && qn > 0.0 && a0 != an)
      set(std::log(q0 / qn) / std::log(a0 / an)); // observed order
    else
      v.text = "n/a (the quantity is not > 0 at both ends)";
  } else if (f.reduce == "relative_change") {
    if (q0 != 0.0)
      set(qn / q0 - 1.0);
    else
      v.text = "n/a (0 at the first value)";
  } else if (f.reduce == "change") {
    v.text = fmt(f.format, q0 * f.scale) + " → " + fmt(f.format, qn * f.scale);
  } else { // crossing: linear between the two runs that bracket the value
    for (size_t k = 0; k + 1 < p.size() && !v.has_value; ++k) {
      const auto [a, q] = p[k];
      const auto [b, r] = p[k + 1];
      if ((q - f.value) * (r - f.value) <= 0.0 && q != r)
        set(a + (f.value - q) * (b - a) / (r - q));
    }
    if (!v.has_value) v.text = "none in " + fmt("%g", a0) + " … " + fmt("%g", an);
  }
  return v;
}

} // namespace

std::vector<std::pair<const FactSpec*, FactValue>> fact_values(const Study& s,
                                                               const std::vector<RunOutcome>& out) {
  std::vector<std::pair<const FactSpec*, FactValue>> values;
  std::map<std::string, FactValue> named;
  for (const FactSpec& f : s.facts) {
    std::vector<std::string> groups = {""};
    if (!f.per.empty()) {
      groups.clear();
      for (size_t i = 0; i < s.runs.size(); ++i) {
        const std::string g = run_key(s, i, f.per);
        if ((f.line.empty() || s.run_lines[i] == f.line) &&
            std::find(groups.begin(), groups.end(), g) == groups.end())
          groups.push_back(g);
      }
    }
    for (const std::string& g : groups) {
      FactValue v = reduce_runs(s, out, f, runs_of(s, out, f, g));
      v.per = g;
      v.label = f.per.empty() ? f.text : f.text + " (" + f.per + " = " + g + ")";
      if (!f.expect.empty() && v.has_value) {
        bool holds = false;
        if (f.expect == "between") holds = f.lo <= v.value && v.value <= f.hi;
        if (f.expect == "at_most") holds = v.value <= f.hi;
        if (f.expect == "at_least") holds = v.value >= f.lo;
        if (f.expect == "abs_below") {
          const auto it = named.find(f.other);
          holds = it != named.end() && it->second.has_value &&
                  std::abs(v.value) < std::abs(it->second.value);
        }
        v.verdict = holds ? "holds" : "does not hold";
      } else if (!f.expect.empty()) {
        v.verdict = "does not hold";
      }
      if (!f.name.empty()) named[f.name] = v;
      values.emplace_back(&f, v);
    }
  }
  return values;
}

std::string facts_markdown(const Study& s, const std::vector<RunOutcome>& out) {
  std::ostringstream md;
  for (const auto& [f, v] : fact_values(s, out)) {
    md << "- " << v.label << ": " << v.text;
    if (!v.run.empty()) md << " (run " << v.run << ")";
    if (!v.verdict.empty()) md << " — " << v.verdict;
    md << '\n';
  }
  return md.str();
}

std::string facts_csv(const Study& s, const std::vector<RunOutcome>& out) {
  std::ostringstream csv;
  csv << "name,per,value,verdict\n";
  for (const auto& [f, v] : fact_values(s, out)) {
    if (f->name.empty()) continue;
    csv << f->name << ',' << v.per << ',' << (v.has_value ? fmt("%.10g", v.value) : "") << ','
        << v.verdict << '\n';
  }
  return csv.str();
}

} // namespace psm::verification
