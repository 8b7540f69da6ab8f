#pragma once
// Cost against error from a study's runs (`lines:` of reports/studies.yaml, docs/harness.md):
// a line per method over the values of `along` (the spacing), each point the median cost over
// the study's repetitions with its range; the cost each line needs to reach a target error
// (interpolated on the log-log line between the bracketing runs); and what a cheap method costs
// at the errors an accurate one reaches. The report's figure plots `lines_dat`, its prose is
// `lines_markdown`: no number is computed in the report's shell.
#include "verification/src/studies.h"

#include <string>
#include <vector>

namespace psm::verification {

struct LinePoint {
  std::string along; ///< the value of the `along` override, as declared
  double along_value = 0.0;
  int n = 0;      ///< runs (repetitions) that gave both quantities
  double x = 0.0; ///< median cost
  double x_min = 0.0, x_max = 0.0;
  double y = 0.0; ///< median error (>= 0)
};

struct Line {
  std::string name;
  std::vector<LinePoint> points;    ///< by `along` value, largest (coarsest) first
  std::vector<std::string> missing; ///< `along` values with no usable run, and why
};

/// The lines of a study with `lines` (outcomes in the order of study.runs); a line named in
/// `lines` or by a run block appears once, in first-seen order. A run that is not `ok` or lacks
/// x or y (or the reference value, with relative_to) is left out and named in `missing`.
std::vector<Line> study_lines(const Study& study, const std::vector<RunOutcome>& outcomes);

/// The cost to reach an error: `reached` interpolated between the bracketing points (log x
/// linear in log y); `at_coarsest` when the first point is already at or below it (x is then
/// that point's cost: an upper bound); `extrapolated` when asked and the last step still lowers
/// the error: the `along` value on that step's observed order, the cost the finest run's times
/// (along_finest / along)^2 (the growth of the unknowns in 2D: a lower bound for a solver at
/// least linear in them); else `not_reached`.
struct Reach {
  enum class Kind { reached, at_coarsest, extrapolated, not_reached };
  Kind kind = Kind::not_reached;
  double x = 0.0;
  double along_value = 0.0; ///< the `along` value there, interpolated the same way (log-log)
};
Reach cost_to_reach(const Line& line, double target, bool extrapolate = false);

/// For gnuplot: a block per line (two blank lines between blocks), its first row a header
/// `"name" x x_min x_max y along` (so `title columnheader(1)`), then a row per point.
std::string lines_dat(const std::vector<Line>& lines);

/// The Markdown the report includes: a table of the points (error: median cost [range]) per
/// line and `along` value, a table of the cost to reach each target, and a sentence per
/// cost_to_match pair; along values times lines.along_scale, under lines.along_label.
std::string lines_markdown(const Study& study, const std::vector<Line>& lines);

} // namespace psm::verification
