// A study's derived quantities, cells of one line, named tables, facts along an axis with their
// claims, and curves read by column name (study_derived.h, study_tables.h, study_facts.h): each
// on a hand-made set of runs whose results are worked out by hand below.
#include "verification/src/study_derived.h"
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

const std::string kFile = "psm_verify_test_study_derived.yaml";
std::string write_temp(const std::string& text) {
  return testing::write_temp(text, kFile);
}
std::string load_error(const std::string& text) {
  return testing::load_error(text, kFile);
}

// Two spacings; at each the FEM's peak and the particle model's (explicit and event-driven).
const char* kStudy = R"(studies:
  - id: chain
    title: chain
    runs:
      - {case: dogbone-tension, solver: psm_fem, line: FEM, for_each: {particles.spacing: ["0.004", "0.002"]}}
      - {case: dogbone-tension, line: rate-free, set: {solver.method: event-driven},
         for_each: {particles.spacing: ["0.004", "0.002"]}}
      - {case: dogbone-tension, line: explicit, for_each: {particles.spacing: ["0.004", "0.002"]}}
    columns: [peak_force, first_break_force, final_force_ratio, stop_reason]
    derived:
      - {name: vs_fem, of: peak_force, relative_to: FEM, match: [particles.spacing]}
      - {name: fem_peak, of: peak_force, reference: FEM, match: [particles.spacing]}
      - {name: end_force, of: peak_force, times: final_force_ratio}
      - {name: vs_100, of: peak_force, relative_to_value: 100}
    table:
      - name: chain
        rows: [particles.spacing]
        columns: line
        cells: [{quantity: peak_force, title: peak, scale: 1.0e-3, format: "%.3f"},
                {quantity: first_break_force, title: first break, line: rate-free},
                {quantity: vs_fem, title: "vs FEM [%]", scale: 100, format: "%+.1f", line: rate-free}]
        format: "%.0f"
      - name: fem
        rows: [solver]
        cells: [peak_force]
    facts:
      - {name: gap_order, text: order of the gap, quantity: vs_fem, reduce: order, along: particles.spacing, line: rate-free, format: "%.2f"}
      - {text: h where the explicit peak is 110, quantity: peak_force, reduce: crossing, value: 110, along: particles.spacing, line: explicit, format: "%.4f"}
      - {text: explicit peak, quantity: peak_force, reduce: change, along: particles.spacing, line: explicit, format: "%.0f"}
      - {text: explicit change, quantity: peak_force, reduce: relative_change, along: particles.spacing, line: explicit, format: "%+.3f"}
      - {text: stops, quantity: stop_reason, reduce: tally}
      - {name: rate_free_gap, text: rate-free vs FEM, quantity: vs_fem, reduce: max_abs, line: rate-free, format: "%.2f",
         expect: {between: [0.05, 0.30]}}
      - {text: explicit vs FEM, quantity: vs_fem, reduce: max_abs, line: explicit, format: "%.2f", expect: {abs_below: rate_free_gap}}
      - {text: peak per h, quantity: peak_force, reduce: max, per: particles.spacing, format: "%.0f"}
)";

std::vector<RunOutcome> outcomes() {
  std::vector<RunOutcome> out(6);
  // FEM 100, 80; rate-free 120 (first break 90), 88 (70); explicit 130, 100
  out[0].summary = {{"status", "ok"}, {"peak_force", "100"}};
  out[1].summary = {{"status", "ok"}, {"peak_force", "80"}};
  out[2].summary = {{"status", "ok"},
                    {"peak_force", "120"},
                    {"first_break_force", "90"},
                    {"final_force_ratio", "0.5"},
                    {"stop_reason", "collapse"}};
  out[3].summary = {{"status", "ok"},
                    {"peak_force", "88"},
                    {"first_break_force", "70"},
                    {"stop_reason", "collapse"}};
  out[4].summary = {{"status", "ok"}, {"peak_force", "130"}, {"stop_reason", "end"}};
  out[5].summary = {{"status", "ok"}, {"peak_force", "100"}, {"first_break_force", "75"}};
  return out;
}

// shall compute each derived quantity from the run and its reference run at the same spacing
TEST(StudyDerived, RelativeToTheReferenceLineAtTheSameKey) {
  const Study s = load_studies(write_temp(kStudy))[0];
  std::vector<RunOutcome> out = outcomes();
  apply_derived(s, out);
  EXPECT_DOUBLE_EQ(std::stod(out[2].summary.at("vs_fem")), 0.2);   // 120 / 100 - 1
  EXPECT_NEAR(std::stod(out[3].summary.at("vs_fem")), 0.1, 1e-15); // 88 / 80 - 1
  EXPECT_DOUBLE_EQ(std::stod(out[5].summary.at("vs_fem")), 0.25);  // 100 / 80 - 1
  EXPECT_EQ(out[3].summary.at("fem_peak"), "80");
  EXPECT_DOUBLE_EQ(std::stod(out[2].summary.at("end_force")), 60.0);
  EXPECT_EQ(out[3].summary.count("end_force"), 0u); // no final_force_ratio
  EXPECT_DOUBLE_EQ(std::stod(out[4].summary.at("vs_100")), 0.3);
  // the derived columns are in the tidy CSV
  EXPECT_NE(study_csv(s, out).find(",vs_fem,fem_peak,end_force,vs_100\n"), std::string::npos);
}

// shall fill a cell of one line only in that line's group, leave out a column no row fills
// (first break of FEM and explicit), and name the cells by their titles
TEST(StudyDerived, CellsOfOneLineAndNamedTables) {
  const Study s = load_studies(write_temp(kStudy))[0];
  ASSERT_EQ(s.tables.size(), 2u);
  EXPECT_EQ(s.tables[0].name, "chain");
  std::vector<RunOutcome> out = outcomes();
  apply_derived(s, out);
  EXPECT_EQ(table_csv(s, out, 0), "particles.spacing,FEM peak,rate-free peak,rate-free first "
                                  "break,rate-free vs FEM [%],explicit peak\n"
                                  "0.004,0.100,0.120,90,+20.0,0.130\n"
                                  "0.002,0.080,0.088,70,+10.0,0.100\n");
  EXPECT_EQ(table_csv(s, out, 1), "solver,peak_force\npsm_fem,100\npsm,120\n");
}

// shall reduce along the spacing: order, crossing, change, relative change, tally, per value,
// and judge the claims
TEST(StudyDerived, FactsAlongAnAxisAndTheirClaims) {
  const Study s = load_studies(write_temp(kStudy))[0];
  std::vector<RunOutcome> out = outcomes();
  apply_derived(s, out);
  const std::string md = facts_markdown(s, out);
  // ln(0.2 / 0.1) / ln(0.004 / 0.002) = 1
  EXPECT_NE(md.find("- order of the gap: 1.00\n"), std::string::npos) << md;
  // 130 at 0.004, 100 at 0.002: 110 at 0.004 - 20 / 30 * 0.002
  EXPECT_NE(md.find("- h where the explicit peak is 110: 0.0027\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- explicit peak: 130 → 100\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- explicit change: -0.231\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- stops: 2 × collapse, 1 × end\n"), std::string::npos) << md;
  EXPECT_NE(md.find("- rate-free vs FEM: 0.20 (run " + s.runs[2].id() + ") — holds\n"),
            std::string::npos)
      << md;
  // explicit 0.30 (at 0.004) is not below 0.20
  EXPECT_NE(md.find("- explicit vs FEM: 0.30 (run " + s.runs[4].id() + ") — does not hold\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("- peak per h (particles.spacing = 0.002): 100 (run"), std::string::npos) << md;
  const std::string csv = facts_csv(s, out);
  EXPECT_NE(csv.find("gap_order,,1,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("rate_free_gap,,0.2,holds\n"), std::string::npos) << csv;
}

// shall read the curve's columns by name, a block per line titled by it, and name the file and
// the column it lacks
TEST(StudyDerived, CurvesNeedOneRunPerLine) {
  std::string text = kStudy;
  text.replace(text.find("    facts:"), 0,
               "    curves: {file: curve.csv, x: displacement, y: force}\n");
  text.replace(text.find("for_each: {particles.spacing: [\"0.004\", \"0.002\"]}}\n      - {case: "
                         "dogbone-tension, line: rate-free"),
               std::string("for_each: {particles.spacing: [\"0.004\", \"0.002\"]}}").size(),
               "set: {particles.spacing: \"0.004\"}}");
  EXPECT_NE(load_error(text).find("line 'rate-free' has more than one run"), std::string::npos)
      << load_error(text);
}

TEST(StudyDerived, CurvesAreReadByColumnName) {
  const char* one = R"(studies:
  - id: curves
    title: curves
    runs:
      - {case: dogbone-tension, solver: psm_fem, line: FEM Rankine}
      - {case: dogbone-tension, line: psm}
    columns: [peak_force]
    curves: {file: curve.csv, x: displacement, y: force}
)";
  const Study s = load_studies(write_temp(one))[0];
  const fs::path dir =
      fs::temp_directory_path() / ("psm_verify_test_curves_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "curve.csv") << "step,force,displacement\n0,0,0\n1,5,0.1\n";
  std::ofstream(dir / "b" / "curve.csv") << "step,displacement,force\n0,0,0\n1,0.2,7\n";
  std::vector<RunOutcome> out(2);
  out[0].summary = out[1].summary = {{"status", "ok"}};
  out[0].dir = (dir / "a").string();
  out[1].dir = (dir / "b").string();
  EXPECT_EQ(curves_dat(s, out), "\"FEM Rankine\" displacement force\n0 0\n0.1 5\n\n\n\"psm\" "
                                "displacement force\n0 0\n0.2 7\n");
  std::ofstream(dir / "b" / "curve.csv") << "step,u,force\n0,0,0\n";
  try {
    curves_dat(s, out);
    ADD_FAILURE() << "a curve without its column was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("curve.csv: no column 'displacement' (study curves"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// shall name files by line, a run of other characters as one _
TEST(StudyDerived, FileSafeLineNames) {
  EXPECT_EQ(file_safe("psm psi = 10"), "psm_psi_10");
  EXPECT_EQ(file_safe("3 DEM, conventional"), "3_DEM_conventional");
  EXPECT_EQ(file_safe("FEM P1, CG+AMG"), "FEM_P1_CG_AMG");
  EXPECT_EQ(file_safe("paper-fit8"), "paper-fit8");
}

// shall refuse derived quantities, cells and facts that name what the study does not have
TEST(StudyDerived, MalformedDerivedCellsAndFactsNameTheKey) {
  const auto expect_error = [](const std::string& from, const std::string& to,
                               const std::string& message) {
    std::string bad = kStudy;
    bad.replace(bad.find(from), from.size(), to);
    const std::string e = load_error(bad);
    EXPECT_NE(e.find(message), std::string::npos) << e;
  };
  expect_error("relative_to: FEM,", "relative_to: FEM P2,",
               "derived.0.relative_to: 'FEM P2' is not the line of any run block");
  expect_error("match: [particles.spacing]}\n      - {name: fem_peak",
               "match: [particles.seed]}\n      - {name: fem_peak",
               "derived.0.match: 'particles.seed' is not solver, case or an override");
  expect_error("times: final_force_ratio}", "times: final_force_ratio, relative_to_value: 3}",
               "derived.2: give one of relative_to, reference, relative_to_value, times");
  expect_error("{name: vs_100", "{name: peak_force",
               "derived.3.name: 'peak_force' is already a column");
  expect_error("line: rate-free},\n                {quantity: vs_fem",
               "line: lammps},\n                {quantity: vs_fem",
               "table.0.cells.1.line: 'lammps' is not the line of any run block");
  expect_error("- name: fem\n", "- name: chain\n", "table.1.name: 'chain' used twice");
  expect_error("reduce: order, along: particles.spacing,", "reduce: order,",
               "facts.0.along: missing (reduce order needs it)");
  expect_error("reduce: crossing, value: 110,", "reduce: crossing,",
               "facts.1.value: missing (reduce crossing needs it)");
  expect_error("abs_below: rate_free_gap", "abs_below: nothing",
               "facts.6.expect.abs_below: 'nothing' is not the name of a fact before this one");
  expect_error("expect: {between: [0.05, 0.30]}", "expect: {near: 0.2}",
               "facts.5.expect: 'near' (valid: between, at_most, at_least, abs_below)");
}

} // namespace
} // namespace psm::verification
