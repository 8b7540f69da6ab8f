#pragma once
// A study's table, facts and exported files (`table`, `facts`, `export` of reports/studies.yaml,
// docs/harness.md): what the report prints and plots, computed here, never in its shell.
#include "verification/src/studies.h"

#include <string>
#include <utility>
#include <vector>

namespace psm::verification {

/// The table as CSV: the row keys, the row quantities, then a column per column value and cell
/// quantity ("VALUE QUANTITY", or "VALUE" where there is one cell quantity, or "QUANTITY"
/// without `columns`); cells times `scale` in `format`, empty where no ok run has the value.
/// A row's cell is the first ok run's of that row and column value (repetition 0 first).
/// A cell with `line` is filled in that line's runs only; a column no row fills is left out.
/// `k`: which of the study's tables.
std::string table_csv(const Study& study, const std::vector<RunOutcome>& outcomes, size_t k = 0);
/// The same table in Markdown ("—" for an empty cell).
std::string table_markdown(const Study& study, const std::vector<RunOutcome>& outcomes,
                           size_t k = 0);

/// For gnuplot (`curves:`): a block per line (two blank lines between blocks) from the file of
/// its run (repetition 0, ok; a run without the file is left out), its header `"LINE" X Y` (so
/// `title columnheader(1)`), then the x and y columns of every row, found by name; throws
/// naming the file and the column where the file lacks one.
std::string curves_dat(const Study& study, const std::vector<RunOutcome>& outcomes);

/// A line name as a file name: each run of characters other than letters, digits, . - _
/// becomes one _ ("psm psi = 10" -> psm_psi_10).
std::string file_safe(std::string label);

/// The files to export: (the run's file, OUT/ID.LINE.FILE) for each ok run of repetition 0
/// whose folder has it; LINE made file-name safe.
std::vector<std::pair<std::string, std::string>>
export_files(const Study& study, const std::vector<RunOutcome>& outcomes,
             const std::string& out_dir);

} // namespace psm::verification
