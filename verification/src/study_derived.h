#pragma once
// A study's derived quantities (`derived:` of reports/studies.yaml, docs/harness.md): per run, a
// quantity relative to a reference line's run (the FEM's peak on the same particles), that
// reference's value, a quantity relative to a stated value, or the product of two quantities;
// added to the runs' summaries so that the CSV, tables and facts read them as columns.
#include "verification/src/studies.h"

#include <string>
#include <vector>

namespace psm::verification {

/// The value of an override, line, solver or case key of run i ("" where the run has none).
std::string run_key(const Study& study, size_t i, const std::string& key);

/// Adds each derived quantity to the summaries of `outcomes` (in the order of study.runs), in the
/// order declared (a derived quantity may use one declared before it). Left out where the run is
/// not ok, lacks a quantity, has no reference run or the reference value is 0. Values "%.17g".
void apply_derived(const Study& study, std::vector<RunOutcome>& outcomes);

} // namespace psm::verification
