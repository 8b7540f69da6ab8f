#include "verification/src/study_tables.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

namespace psm::verify {

namespace {

std::string key_of(const Study& s, size_t i, const std::string& key) {
  if (key == "line") return s.run_lines[i];
  if (key == "solver") return s.runs[i].solver;
  if (key == "case") return s.runs[i].case_name;
  for (const auto& [k, v] : s.runs[i].overrides)
    if (k == key) return v;
  return "";
}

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

Grid grid_of(const Study& s, const std::vector<RunOutcome>& outcomes) {
  const TableSpec& t = *s.table;
  Grid g;
  std::vector<size_t> row_of(s.runs.size()), col_of(s.runs.size(), 0);
  for (size_t i = 0; i < s.runs.size(); ++i) {
    std::vector<std::string> r;
    for (const std::string& k : t.rows) r.push_back(key_of(s, i, k));
    auto it = std::find(g.rows.begin(), g.rows.end(), r);
    if (it == g.rows.end()) g.rows.push_back(r), it = g.rows.end() - 1;
    row_of[i] = it - g.rows.begin();
    const std::string c = t.columns.empty() ? "" : key_of(s, i, t.columns);
    auto jt = std::find(g.columns.begin(), g.columns.end(), c);
    if (jt == g.columns.end()) g.columns.push_back(c), jt = g.columns.end() - 1;
    col_of[i] = jt - g.columns.begin();
  }
  const size_t nc = t.cells.size();
  g.cells.assign(g.rows.size(), std::vector<std::string>(g.columns.size() * nc));
  g.row_q.assign(g.rows.size(), std::vector<std::string>(t.row_quantities.size()));
  // Repetition 0 first, then the others: a cell takes the first ok run that has its quantity.
  std::vector<size_t> order(s.runs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return s.runs[a].repetition < s.runs[b].repetition; });
  for (size_t i : order) {
    if (i >= outcomes.size() || !ok(outcomes[i])) continue;
    const Summary& sum = outcomes[i].summary;
    for (size_t q = 0; q < nc; ++q) {
      std::string& c = g.cells[row_of[i]][col_of[i] * nc + q];
      if (c.empty())
        if (const std::optional<double> v = number(sum, t.cells[q])) c = fmt(t.format, *v * t.scale);
    }
    for (size_t q = 0; q < t.row_quantities.size(); ++q) {
      std::string& c = g.row_q[row_of[i]][q];
      if (c.empty() && sum.count(t.row_quantities[q])) c = sum.at(t.row_quantities[q]);
    }
  }
  return g;
}

std::vector<std::string> header(const Study& s, const Grid& g) {
  const TableSpec& t = *s.table;
  std::vector<std::string> h = t.rows;
  h.insert(h.end(), t.row_quantities.begin(), t.row_quantities.end());
  for (const std::string& c : g.columns)
    for (const std::string& q : t.cells)
      h.push_back(t.columns.empty() ? q : t.cells.size() == 1 ? c : c + " " + q);
  return h;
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
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

} // namespace

std::string table_csv(const Study& study, const std::vector<RunOutcome>& outcomes) {
  if (!study.table) return "";
  const Grid g = grid_of(study, outcomes);
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& cells) {
    for (size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << csv_cell(cells[i]);
    out << '\n';
  };
  line(header(study, g));
  for (size_t r = 0; r < g.rows.size(); ++r) line(row(g, r));
  return out.str();
}

std::string table_markdown(const Study& study, const std::vector<RunOutcome>& outcomes) {
  if (!study.table) return "";
  const Grid g = grid_of(study, outcomes);
  std::ostringstream out;
  const auto line = [&](const std::vector<std::string>& cells) {
    out << '|';
    for (const std::string& c : cells) out << ' ' << (c.empty() ? "—" : c) << " |";
    out << '\n';
  };
  const std::vector<std::string> h = header(study, g);
  line(h);
  out << '|';
  for (size_t i = 0; i < h.size(); ++i) out << "---|";
  out << '\n';
  for (size_t r = 0; r < g.rows.size(); ++r) line(row(g, r));
  return out.str();
}

std::string facts_markdown(const Study& study, const std::vector<RunOutcome>& outcomes) {
  std::ostringstream out;
  for (const FactSpec& f : study.facts) {
    double best = 0.0;
    std::string at;
    for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
      if (!ok(outcomes[i]) || (!f.line.empty() && study.run_lines[i] != f.line)) continue;
      const std::optional<double> v = number(outcomes[i].summary, f.quantity);
      if (!v) continue;
      const double x = f.reduce == "max_abs" ? std::abs(*v) : *v;
      const bool better = at.empty() || (f.reduce == "min" ? x < best : x > best);
      if (better) best = x, at = study.runs[i].id();
    }
    out << "- " << f.text << ": " << (at.empty() ? "no run" : fmt(f.format, best) + " (run " + at + ")")
        << '\n';
  }
  return out.str();
}

std::vector<std::pair<std::string, std::string>> export_files(const Study& study,
                                                              const std::vector<RunOutcome>& outcomes,
                                                              const std::string& out_dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    if (study.runs[i].repetition != 0 || !ok(outcomes[i])) continue;
    std::string label = study.run_lines[i];
    for (char& c : label)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) c = '_';
    for (const std::string& f : study.exports) {
      const std::string from = outcomes[i].dir + "/" + f;
      if (std::filesystem::exists(from))
        out.emplace_back(from, out_dir + "/" + study.id + "." + label + "." + f);
    }
  }
  return out;
}

} // namespace psm::verify
