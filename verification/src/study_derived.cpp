#include "verification/src/study_derived.h"

#include "verification/src/checks.h"

#include <cstdio>
#include <optional>

namespace psm::verification {

namespace {

bool ok(const RunOutcome& r) {
  return r.summary.count("status") && r.summary.at("status") == "ok";
}

std::string text_of(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The reference run of run i: the ok run of repetition 0 of d.line whose match keys equal i's.
std::optional<size_t> reference_of(const Study& s, const std::vector<RunOutcome>& out,
                                   const DerivedSpec& d, size_t i) {
  for (size_t j = 0; j < s.runs.size() && j < out.size(); ++j) {
    if (s.run_lines[j] != d.line || s.runs[j].repetition != 0 || !ok(out[j])) continue;
    bool same = true;
    for (const std::string& k : d.match)
      same = same && run_key(s, j, k) == run_key(s, i, k);
    if (same) return j;
  }
  return std::nullopt;
}

} // namespace

std::string run_key(const Study& s, size_t i, const std::string& key) {
  if (key == "line") return s.run_lines[i];
  if (key == "solver") return s.runs[i].solver;
  if (key == "case") return s.runs[i].case_name;
  for (const auto& [k, v] : s.runs[i].overrides)
    if (k == key) return v;
  return "";
}

void apply_derived(const Study& s, std::vector<RunOutcome>& out) {
  for (const DerivedSpec& d : s.derived)
    for (size_t i = 0; i < s.runs.size() && i < out.size(); ++i) {
      if (!ok(out[i])) continue;
      const std::optional<double> v = number(out[i].summary, d.of);
      if (!v) continue;
      std::optional<double> result;
      if (d.kind == "relative_to_value") {
        result = *v / d.value - 1.0; // the relative difference to a stated value
      } else if (d.kind == "times") {
        if (const std::optional<double> w = number(out[i].summary, d.times)) result = *v * *w;
      } else if (const std::optional<size_t> j = reference_of(s, out, d, i)) {
        const std::optional<double> r = number(out[*j].summary, d.of);
        if (r && d.kind == "reference") result = *r;
        if (r && d.kind == "relative_to" && *r != 0.0) result = *v / *r - 1.0;
      }
      if (result) out[i].summary[d.name] = text_of(*result);
    }
}

} // namespace psm::verification
