#pragma once
// A study's facts (`facts:` of reports/studies.yaml, docs/harness.md): the numbers of the report's
// prose, reduced over the runs (the largest error, the observed order of a gap over h, where a
// peak crosses a value, how a quantity changes along an axis, a tally of stop reasons), each
// judged against the claim it supports where it states one. Computed here, never in the shell.
#include "verification/src/studies.h"

#include <string>
#include <vector>

namespace psm::verification {

struct FactValue {
  std::string label;  ///< TEXT, or "TEXT (PER = v)"
  std::string per;    ///< the value of `per` ("" without)
  std::string text;   ///< the formatted value ("no run" where none has it)
  double value = 0.0; ///< the number (times scale) where there is one
  bool has_value = false;
  std::string run;     ///< max, min, max_abs: the run that gave it
  std::string verdict; ///< "holds" | "does not hold" | "" (no expect)
};

/// Each fact's values in declared order (one per value of `per`, in first-seen order).
std::vector<std::pair<const FactSpec*, FactValue>>
fact_values(const Study& study, const std::vector<RunOutcome>& outcomes);

/// A Markdown list, one item per value: "TEXT: VALUE (run ID)", with "— holds" / "— does not
/// hold" where the fact states a claim; "TEXT: no run" where none has the quantity.
std::string facts_markdown(const Study& study, const std::vector<RunOutcome>& outcomes);

/// name,per,value,text,verdict: the named facts' numbers (%.10g) for gnuplot and scripts.
std::string facts_csv(const Study& study, const std::vector<RunOutcome>& outcomes);

} // namespace psm::verification
