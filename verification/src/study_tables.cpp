#include "verification/src/study_tables.h"

#include "verification/src/study_derived.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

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

struct Grid {
  std::vector<std::vector<std::string>> rows;  ///< row key values, first-seen order
  std::vector<std::string> columns;            ///< column values, first-seen order
  std::vector<std::vector<std::string>> row_q; ///< row quantities per row
  /// cells[row][column * n_cells + cell]
  std::vector<std::vector<std::string>> cells;
};

Grid grid_of(const Study& s, const TableSpec& t, const std::vector<RunOutcome>& outcomes) {
  Grid g;
  constexpr size_t none = static_cast<size_t>(-1);
  std::vector<size_t> row_of(s.runs.size(), none), col_of(s.runs.size(), 0);
  for (size_t i = 0; i < s.runs.size(); ++i) {
    std::vector<std::string> r;
    bool any = false;
    for (const std::string& k : t.rows)
      r.push_back(run_key(s, i, k)), any = any || !r.back().empty();
    if (!any) continue; // a run that sets none of the row keys is not in the table
    auto it = std::find(g.rows.begin(), g.rows.end(), r);
    if (it == g.rows.end()) g.rows.push_back(r), it = g.rows.end() - 1;
    row_of[i] = it - g.rows.begin();
    const std::string c = t.columns.empty() ? "" : run_key(s, i, t.columns);
    auto jt = std::find(g.columns.begin(), g.columns.end(), c);
    if (jt == g.columns.end()) g.columns.push_back(c), jt = g.columns.end() - 1;
    col_of[i] = jt - g.columns.begin();
  }
  const size_t nc = t.cells.size();
  g.cells.assign(g.rows.size(), std::vector<std::string>(g.columns.size() * nc));
  g.row_q.assign(g.rows.size(), std::vector<std::string>(t.row_quantities.size()));
  // Repetition 0 first, then the others: a cell takes the first ok run that has its quantity.
  std::vector<size_t> order(s.runs.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return s.runs[a].repetition < s.runs[b].repetition; });
  for (size_t i : order) {
    if (i >= outcomes.size() || row_of[i] == none || !ok(outcomes[i])) continue;
    const RunSummary& sum = outcomes[i].summary;
    for (size_t q = 0; q < nc; ++q) {
      const CellSpec& cs = t.cells[q];
      if (!cs.line.empty() && s.run_lines[i] != cs.line) continue;
      std::string& c = g.cells[row_of[i]][col_of[i] * nc + q];
      if (c.empty())
        if (const std::optional<double> v = number(sum, cs.quantity))
          c = fmt(cs.format.empty() ? t.format : cs.format, *v * cs.scale.value_or(t.scale));
    }
    for (size_t q = 0; q < t.row_quantities.size(); ++q) {
      std::string& c = g.row_q[row_of[i]][q];
      if (c.empty() && sum.count(t.row_quantities[q])) c = sum.at(t.row_quantities[q]);
    }
  }
  return g;
}

std::vector<std::string> header(const TableSpec& t, const Grid& g) {
  std::vector<std::string> h = t.rows;
  h.insert(h.end(), t.row_quantities.begin(), t.row_quantities.end());
  for (const std::string& c : g.columns)
    for (const CellSpec& cs : t.cells) {
      const std::string q = cs.title.empty() ? cs.quantity : cs.title;
      h.push_back(t.columns.empty() ? q : t.cells.size() == 1 ? c : c + " " + q);
    }
  return h;
}

/// Leaves out the columns no row fills (a cell of one line in the other lines' groups).
void drop_empty_columns(std::vector<std::string>& h, Grid& g, size_t n_keys) {
  for (size_t c = h.size(); c-- > n_keys;) {
    bool empty = true;
    for (size_t r = 0; r < g.rows.size(); ++r)
      empty = empty && g.cells[r][c - n_keys].empty();
    if (!empty) continue;
    h.erase(h.begin() + static_cast<long>(c));
    for (auto& row : g.cells)
      row.erase(row.begin() + static_cast<long>(c - n_keys));
  }
}

std::vector<std::string> row(const Grid& g, size_t r) {
  std::vector<std::string> out = g.rows[r];
  out.insert(out.end(), g.row_q[r].begin(), g.row_q[r].end());
  out.insert(out.end(), g.cells[r].begin(), g.cells[r].end());
  return out;
}

std::string csv_cell(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// Table k's grid and header, its empty columns dropped: what both formats print.
struct BuiltTable {
  Grid grid;
  std::vector<std::string> header;
};
BuiltTable build_table(const Study& study, const TableSpec& t,
                       const std::vector<RunOutcome>& outcomes) {
  BuiltTable b{grid_of(study, t, outcomes), {}};
  b.header = header(t, b.grid);
  drop_empty_columns(b.header, b.grid, t.rows.size() + t.row_quantities.size());
  return b;
}

} // namespace

std::string table_csv(const Study& study, const std::vector<RunOutcome>& outcomes, size_t k) {
  if (k >= study.tables.size()) return "";
  const BuiltTable b = build_table(study, study.tables[k], outcomes);
  const Grid& g = b.grid;
  const std::vector<std::string>& h = b.header;
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i)
      out << (i ? "," : "") << csv_cell(cells[i]);
    out << '\n';
  };
  line(h);
  for (size_t r = 0; r < g.rows.size(); ++r)
    line(row(g, r));
  return out.str();
}

std::string table_markdown(const Study& study, const std::vector<RunOutcome>& outcomes, size_t k) {
  if (k >= study.tables.size()) return "";
  const BuiltTable b = build_table(study, study.tables[k], outcomes);
  const Grid& g = b.grid;
  const std::vector<std::string>& h = b.header;
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& cells) {
    out << '|';
    for (const std::string& c : cells)
      out << ' ' << (c.empty() ? "—" : c) << " |";
    out << '\n';
  };
  line(h);
  out << '|';
  for (size_t i = 0; i < h.size(); ++i)
    out << "---|";
  out << '\n';
  for (size_t r = 0; r < g.rows.size(); ++r)
    line(row(g, r));
  return out.str();
}

std::string file_safe(std::string label) {
  std::string out;
  for (char c : label) {
    const bool safe =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_';
    if (safe)
      out += c;
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  return out;
}

std::string curves_dat(const Study& study, const std::vector<RunOutcome>& outcomes) {
  if (!study.curves) return "";
  const CurvesSpec& c = *study.curves;
  std::ostringstream out;
  bool first = true;
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    if (study.runs[i].repetition != 0 || !ok(outcomes[i])) continue;
    const std::string path = outcomes[i].dir + "/" + c.file;
    std::ifstream in(path);
    if (!in) continue;
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    {
      std::stringstream hs(line);
      for (std::string f; std::getline(hs, f, ',');)
        names.push_back(f);
    }
    const auto col = [&](const std::string& n) -> size_t {
      const auto it = std::find(names.begin(), names.end(), n);
      if (it == names.end())
        throw std::runtime_error(path + ": no column '" + n + "' (study " + study.id +
                                 ", curves; the file's columns: " + line + ")");
      return static_cast<size_t>(it - names.begin());
    };
    const size_t ix = col(c.x), iy = col(c.y);
    if (!first) out << "\n\n";
    first = false;
    std::string name = study.run_lines[i];
    for (char& ch : name)
      if (ch == '"') ch = '\'';
    out << '"' << name << "\" " << c.x << ' ' << c.y << '\n';
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string v; std::getline(ls, v, ',');)
        f.push_back(v);
      if (f.size() > std::max(ix, iy)) out << f[ix] << ' ' << f[iy] << '\n';
    }
  }
  return out.str();
}

std::vector<std::pair<std::string, std::string>>
export_files(const Study& study, const std::vector<RunOutcome>& outcomes,
             const std::string& out_dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    if (study.runs[i].repetition != 0 || !ok(outcomes[i])) continue;
    const std::string label = file_safe(study.run_lines[i]);
    for (const std::string& f : study.exports) {
      const std::string from = outcomes[i].dir + "/" + f;
      if (std::filesystem::exists(from))
        out.emplace_back(from, out_dir + "/" + study.id + "." + label + "." + f);
    }
  }
  return out;
}

} // namespace psm::verification
