#pragma once
// Declared studies (reports/studies.yaml): the runs a report section needs (cases x variants x
// solvers) and the quantities to collect from them, run through the harness's runner (in
// parallel, in the run store it shares with the checks) into one tidy CSV per study: a row per
// run, a column per override and per quantity (docs/harness.md, "Studies"). A study may declare
// `lines` (cost against error, a line per method over `along`: study_lines.h) and `repeat` (each
// run that many times, for the spread of its timings).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "verification/src/runner.h"

namespace psm::verify {

/// `lines:` of a study: cost (x) against error (y), one line per run block's `line` label, over
/// the values of the override `along`; what study_lines.h computes from them.
struct LinesSpec {
  std::string x;           ///< a summary quantity: the cost (solve_seconds)
  std::string y;           ///< a summary quantity: the error (energy_error_relative)
  std::string along;       ///< the override key a line runs over (particles.spacing)
  std::string x_label;     ///< axis titles of the figure and the tables
  std::string y_label;
  std::string along_label; ///< the tables' name for `along` ("h [mm]")
  double along_scale = 1.0; ///< the tables show along values times this (1e3: m to mm)
  /// A line name: the error is |q / q_ref - 1|, q the y quantity and q_ref the named line's at
  /// the same `along` value (median over repetitions). Empty: the error is the y quantity.
  std::string relative_to;
  std::vector<double> targets; ///< errors whose cost the table gives (interpolated)
  /// cost_to_match: [cheap, accurate]: what the cheap line costs at each error the accurate one
  /// reaches (interpolated, or extrapolated on its finest step).
  std::vector<std::pair<std::string, std::string>> match;
};

/// `table:` of a study: a row per distinct value of `rows` (keys: line, solver, case or an
/// override key), a column group per value of `columns` (one such key, or none), a cell per
/// quantity of `cells`; what study_tables.h writes (ID.table.csv, ID.table.md).
struct TableSpec {
  std::vector<std::string> rows;
  std::string columns;                     ///< "" : one column group
  std::vector<std::string> cells;          ///< quantities per row and column value
  std::vector<std::string> row_quantities; ///< shown once per row (its first run's)
  std::string format = "%.4g";             ///< printf format of a cell (times `scale`)
  double scale = 1.0;
};

/// `facts:` of a study: a number of the prose, reduced over the runs (of one line, if given).
struct FactSpec {
  std::string text;     ///< what the number is, as the prose says it
  std::string quantity; ///< a column of the study
  std::string reduce;   ///< max | min | max_abs
  std::string line;     ///< "" : every run
  std::string format = "%.3g";
};

struct Study {
  std::string id;
  std::string title;
  std::string label;                  ///< report | full
  std::vector<RunSpec> runs;          ///< every point of every run block's for_each product,
                                      ///< each `repeat` times (repetition 0 .. repeat - 1; a
                                      ///< block's own `repeat` before the study's)
  std::vector<std::string> run_lines; ///< the `line` of each run's block (empty if none)
  std::vector<std::string> columns;   ///< summary quantities, in order
  double timeout_seconds = 1800.0;
  int repeat = 1; ///< the study's; a run block may state its own
  std::optional<LinesSpec> lines;
  std::optional<TableSpec> table;
  std::vector<FactSpec> facts;
  /// `export:` files each run's folder has, copied to OUT/ID.LINE.FILE (one run per line).
  std::vector<std::string> exports;
};

/// Parses a studies file; throws std::runtime_error naming the file, the study and the key for
/// an unknown key, a missing field, a for_each that is not a map of non-empty lists, an id used
/// twice, a `lines` whose quantities are not columns or whose lines are not declared, a run
/// block without `line` in a study with `lines` or `export`, a `repeat` that is not 1 to 20, a
/// `table` or `facts` naming what the study does not have, or two runs of one line to export.
std::vector<Study> load_studies(const std::string& path);

/// The tidy table of a study: `solver`, `case`, `line` (if the study names lines), one column
/// per override key that any of its runs sets (empty where a run does not), `repetition` (if
/// repeated), `status`, then the study's columns (empty where the run has no such quantity).
/// Values as the summaries wrote them.
std::string study_csv(const Study& study, const std::vector<RunOutcome>& outcomes);

}  // namespace psm::verify
