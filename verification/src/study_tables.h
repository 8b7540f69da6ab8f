#pragma once
// A study's table, facts and exported files (`table`, `facts`, `export` of reports/studies.yaml,
// docs/harness.md): what the report prints and plots, computed here, never in its shell.
#include <string>
#include <utility>
#include <vector>

#include "verification/src/studies.h"

namespace psm::verify {

/// The table as CSV: the row keys, the row quantities, then a column per column value and cell
/// quantity ("VALUE QUANTITY", or "VALUE" where there is one cell quantity, or "QUANTITY"
/// without `columns`); cells times `scale` in `format`, empty where no ok run has the value.
/// A row's cell is the first ok run's of that row and column value (repetition 0 first).
std::string table_csv(const Study& study, const std::vector<RunOutcome>& outcomes);
/// The same table in Markdown ("—" for an empty cell).
std::string table_markdown(const Study& study, const std::vector<RunOutcome>& outcomes);

/// A Markdown list, one item per fact: "TEXT: VALUE (run ID)"; "TEXT: no run" where none has it.
std::string facts_markdown(const Study& study, const std::vector<RunOutcome>& outcomes);

/// The files to export: (the run's file, OUT/ID.LINE.FILE) for each ok run of repetition 0
/// whose folder has it; LINE made file-name safe.
std::vector<std::pair<std::string, std::string>> export_files(const Study& study,
                                                              const std::vector<RunOutcome>& outcomes,
                                                              const std::string& out_dir);

} // namespace psm::verify
