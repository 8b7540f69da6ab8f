// A study's table, facts and exports (study_tables.h): the pivot by rows and column values with
// hand-checked cells, a fact reduced over one line's runs, and the loader's refusals.
#include "verification/src/study_facts.h"
#include "verification/src/study_tables.h"
#include "verification/tests/study_test_files.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace psm::verification {
namespace {

namespace fs = std::filesystem;

const std::string kFile = "psm_verify_test_study_tables.yaml";
std::string write_temp(const std::string& text) {
  return testing::write_temp(text, kFile);
}
std::string load_error(const std::string& text) {
  return testing::load_error(text, kFile);
}

const char* kTable = R"(studies:
  - id: table1
    title: moduli
    runs:
      - case: five-distributions
        line: psm exact
        set: {model.calibration: exact}
        for_each: {particles.distribution: [hex, grid]}
      - case: five-distributions
        line: psm paper
        set: {model.calibration: paper}
        for_each: {particles.distribution: [hex, grid]}
    columns: [E2_error, nu2_error, n_particles]
    table:
      rows: [particles.distribution]
      columns: line
      cells: [E2_error, nu2_error]
      row_quantities: [n_particles]
      format: "%.2e"
      scale: 100
    facts:
      - {text: largest E2 error of the paper calibration, quantity: E2_error, reduce: max_abs, line: psm paper}
)";

std::vector<RunOutcome> outcomes() {
  std::vector<RunOutcome> out(4);
  out[0].summary = {
      {"status", "ok"}, {"E2_error", "1e-15"}, {"nu2_error", "2e-15"}, {"n_particles", "100"}};
  out[1].summary = {
      {"status", "ok"}, {"E2_error", "3e-15"}, {"nu2_error", "4e-15"}, {"n_particles", "120"}};
  out[2].summary = {
      {"status", "ok"}, {"E2_error", "-0.0058"}, {"nu2_error", "0.106"}, {"n_particles", "100"}};
  out[3].summary = {{"status", "failed"}, {"E2_error", "0.5"}};
  return out;
}

// shall pivot the runs into a row per distribution and a column pair per line, cells times the
// scale in the format, a failed run's cells empty
TEST(StudyTables, TheTableIsAPivotOfTheRuns) {
  const Study s = load_studies(write_temp(kTable))[0];
  const std::string csv = table_csv(s, outcomes());
  EXPECT_EQ(csv, "particles.distribution,n_particles,psm exact E2_error,psm exact nu2_error,"
                 "psm paper E2_error,psm paper nu2_error\n"
                 "hex,100,1.00e-13,2.00e-13,-5.80e-01,1.06e+01\n"
                 "grid,120,3.00e-13,4.00e-13,,\n");
  const std::string md = table_markdown(s, outcomes());
  EXPECT_NE(md.find("| grid | 120 | 3.00e-13 | 4.00e-13 | — | — |"), std::string::npos) << md;
  EXPECT_NE(md.find("|---|---|---|---|---|---|"), std::string::npos) << md;
}

// shall reduce a fact over the ok runs of its line only (the failed run's 0.5 is not taken)
TEST(StudyTables, AFactIsReducedOverItsLine) {
  const Study s = load_studies(write_temp(kTable))[0];
  const std::string md = facts_markdown(s, outcomes());
  EXPECT_EQ(md,
            "- largest E2 error of the paper calibration: 0.0058 (run " + s.runs[2].id() + ")\n");
}

// shall export a file of each line's run under the line's name, and refuse two runs per line
TEST(StudyTables, ExportsAreNamedByLine) {
  std::string text = kTable;
  text.replace(text.find("    facts:"), 0, "    export: [field.csv]\n");
  std::string e = load_error(text);
  EXPECT_NE(e.find("export: line 'psm exact' has more than one run"), std::string::npos) << e;
  std::string one = kTable;
  one.replace(one.find("[hex, grid]"), 11, "[hex]");
  one.replace(one.find("[hex, grid]"), 11, "[hex]");
  one.replace(one.find("    facts:"), 0, "    export: [field.csv]\n");
  const Study t = load_studies(write_temp(one))[0];
  const fs::path dir = fs::temp_directory_path() / "psm_verify_test_export";
  fs::create_directories(dir);
  std::ofstream(dir / "field.csv") << "x\n";
  std::vector<RunOutcome> out(2);
  out[0].summary = {{"status", "ok"}};
  out[0].dir = dir.string();
  out[1].summary = {{"status", "failed"}};
  out[1].dir = dir.string();
  const auto files = export_files(t, out, "/r");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0].second, "/r/table1.psm_exact.field.csv");
}

// shall refuse a table or a fact naming what the study does not have
TEST(StudyTables, MalformedTablesAndFactsNameTheKey) {
  // The error of kTable with its first `what` replaced by `with`.
  const auto error_with = [](const std::string& what, const std::string& with) {
    std::string bad = kTable;
    bad.replace(bad.find(what), what.size(), with);
    return load_error(bad);
  };
  std::string e = error_with("rows: [particles.distribution]", "rows: [particles.seed]");
  EXPECT_NE(
      e.find("study 'table1': table: 'particles.seed' is not line, solver, case or an override"),
      std::string::npos)
      << e;
  e = error_with("cells: [E2_error", "cells: [E3_error");
  EXPECT_NE(e.find("table.cells.0: 'E3_error' is not one of the study's columns"),
            std::string::npos)
      << e;
  e = error_with("\"%.2e\"", "\"%s\"");
  EXPECT_NE(e.find("table.format: '%s' (valid: one printf conversion"), std::string::npos) << e;
  e = error_with("reduce: max_abs", "reduce: mean");
  EXPECT_NE(e.find("facts.0.reduce: 'mean' (valid: max, min, max_abs, order, crossing"),
            std::string::npos)
      << e;
  e = error_with("line: psm paper}", "line: lammps}");
  EXPECT_NE(e.find("facts.0.line: 'lammps' is not the line of any run block"), std::string::npos)
      << e;
}

} // namespace
} // namespace psm::verification
