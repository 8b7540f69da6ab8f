#pragma once
// Declared studies (reports/studies.yaml): the runs a report section needs (cases x variants x
// solvers) and the quantities to collect from them, run through the harness's runner (in
// parallel, in the run store it shares with the checks) into one tidy CSV per study: a row per
// run, a column per override and per quantity (docs/harness.md, "Studies"). A study may declare
// `lines` (cost against error, a line per method over `along`: study_lines.h) and `repeat` (each
// run that many times, for the spread of its timings).
#include "verification/src/runner.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace psm::verification {

/// `lines:` of a study: cost (x) against error (y), one line per run block's `line` label, over
/// the values of the override `along`; what study_lines.h computes from them.
struct LinesSpec {
  std::string x;       ///< a summary quantity: the cost (solve_seconds)
  std::string y;       ///< a summary quantity: the error (energy_error_relative)
  std::string along;   ///< the override key a line runs over (particles.spacing)
  std::string x_label; ///< axis titles of the figure and the tables
  std::string y_label;
  std::string along_label;  ///< the tables' name for `along` ("h [mm]")
  double along_scale = 1.0; ///< the tables show along values times this (1e3: m to mm)
  /// A line name: the error is |q / q_ref - 1|, q the y quantity and q_ref the named line's at
  /// the same `along` value (median over repetitions). Empty: the error is the y quantity.
  std::string relative_to;
  std::vector<double> targets; ///< errors whose cost the table gives (interpolated)
  /// cost_to_match: [cheap, accurate]: what the cheap line costs at each error the accurate one
  /// reaches (interpolated, or extrapolated on its finest step).
  std::vector<std::pair<std::string, std::string>> match;
};

/// A cell of a table: a quantity (a column of the study or a derived one), with its own header
/// title, printf format and scale where given (else the table's), and, with `line`, only in that
/// line's column group (or rows).
struct CellSpec {
  std::string quantity;
  std::string title;  ///< "" : the quantity's name
  std::string format; ///< "" : the table's
  std::optional<double> scale;
  std::string line; ///< "" : every line
};

/// `table:` of a study (a map, or a list of maps each with its `name`): a row per distinct value
/// of `rows` (keys: line, solver, case or an override key; a run that sets none of them is left
/// out), a column group per value of `columns` (one such key, or none), a cell per entry of
/// `cells`; what study_tables.h writes (ID.table.csv, ID.table.md; ID.NAME.table.* if named).
struct TableSpec {
  std::string name; ///< "" : the study's one table
  std::vector<std::string> rows;
  std::string columns;                     ///< "" : one column group
  std::vector<CellSpec> cells;             ///< quantities per row and column value
  std::vector<std::string> row_quantities; ///< shown once per row (its first run's)
  std::string format = "%.4g";             ///< printf format of a cell (times `scale`)
  double scale = 1.0;
};

/// `derived:` of a study: a quantity computed per run from its summary (and a reference run's),
/// added to the run's quantities before the CSV, tables and facts (study_derived.h). One of:
/// relative_to (of / the reference line's of - 1), reference (the reference line's of),
/// relative_to_value (of / value - 1), times (of * times). The reference run is the ok run of
/// repetition 0 of that line whose `match` keys have the run's values.
struct DerivedSpec {
  std::string name;
  std::string of;
  std::string kind; ///< relative_to | reference | relative_to_value | times
  std::string line; ///< relative_to, reference
  std::vector<std::string> match;
  double value = 0.0; ///< relative_to_value
  std::string times;  ///< times
};

/// `curves:` of a study: each line's run's file (repetition 0, ok) read by column names into
/// ID.curves.dat, a block per line (study_tables.h).
struct CurvesSpec {
  std::string file; ///< curve.csv
  std::string x;    ///< a column name of that file (displacement)
  std::string y;    ///< force
};

/// `facts:` of a study: a number of the prose, reduced over the runs (of one line, if given;
/// study_facts.h). reduce: max | min | max_abs (the run's value, and which run), or over the
/// runs in the order of the `along` key's values as declared: order (the observed order of the
/// quantity between the first and last value: ln(q0 / qn) / ln(a0 / an)), crossing (the `along`
/// value where the quantity crosses `value`, linear between the bracketing runs), change
/// ("first → last"), relative_change (last / first - 1); tally ("n × value" per distinct value
/// of a text quantity). `per`: one item per value of that key. `expect`: the claim the number
/// is judged against (between / at_most / at_least, or abs_below: a fact's name, |this| <
/// |that|), printed as "holds" or "does not hold".
struct FactSpec {
  std::string name;     ///< "" or an identifier: ID.facts.csv's key, abs_below's reference
  std::string text;     ///< what the number is, as the prose says it
  std::string quantity; ///< a column of the study or a derived quantity
  std::string reduce;   ///< see above
  std::string line;     ///< "" : every run
  std::string along;    ///< order, crossing, change, relative_change
  std::string per;      ///< "" : one item
  double value = 0.0;   ///< crossing
  std::string format = "%.3g";
  double scale = 1.0; ///< the value times this before formatting
  std::string expect; ///< "" | between | at_most | at_least | abs_below
  double lo = 0.0, hi = 0.0;
  std::string other; ///< abs_below: the other fact's name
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
  std::vector<DerivedSpec> derived;
  std::vector<TableSpec> tables;
  std::vector<FactSpec> facts;
  std::optional<CurvesSpec> curves;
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

} // namespace psm::verification
