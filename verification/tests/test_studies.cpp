// Declared studies (reports/studies.yaml): parsed as strictly as a case file, expanded into the
// cartesian product of their for_each axes, and written as one tidy CSV per study.
#include "common/cases/case_spec.h"
#include "verification/src/studies.h"
#include "verification/tests/study_test_files.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace psm::verification {
namespace {

namespace fs = std::filesystem;

using testing::load_error;
using testing::write_temp;

const char* kStudy = R"(studies:
  - id: chain
    title: a chain
    runs:
      - case: dogbone-tension
        solver: psm_fem
        set: {sweeps: "[]"}
        for_each: {particles.spacing: ["0.004", "0.002"]}
      - case: dogbone-tension
        set: {solver.method: event-driven}
        for_each:
          particles.spacing: ["0.004", "0.002"]
          model.particle_stress: [cst-average, element, intact-average]
    columns: [peak_force, n_events]
)";

// shall expand every run block into the product of its axes, the last axis fastest
TEST(Studies, RunBlocksExpandToTheProductOfTheirAxes) {
  const std::vector<Study> studies = load_studies(write_temp(kStudy));
  ASSERT_EQ(studies.size(), 1u);
  const Study& s = studies[0];
  EXPECT_EQ(s.label, "report");
  ASSERT_EQ(s.runs.size(), 2u + 6u);
  EXPECT_EQ(s.runs[0].solver, "psm_fem");
  EXPECT_EQ(s.runs[2].solver, "psm");
  ASSERT_EQ(s.runs[3].overrides.size(), 3u);
  EXPECT_EQ(s.runs[3].overrides[1].second, "0.004");
  EXPECT_EQ(s.runs[3].overrides[2].second, "element");
  EXPECT_EQ(s.runs[5].overrides[1].second, "0.002");
  EXPECT_EQ(s.runs[5].overrides[2].second, "cst-average");
}

// shall write one row per run, a column per override key (empty where a run does not set it)
// and per quantity (empty where the summary has none), quoting cells with commas
TEST(Studies, TidyCsvHasOneRowPerRunAndEmptyCellsForWhatARunLacks) {
  const Study s = load_studies(write_temp(kStudy))[0];
  std::vector<RunOutcome> outcomes(s.runs.size());
  outcomes[0].summary = {{"status", "ok"}, {"peak_force", "57219.5"}};
  outcomes[2].summary = {{"status", "ok"}, {"peak_force", "6.7e4"}, {"n_events", "143"}};
  outcomes[3].summary = {{"status", "failed"}, {"peak_force", "1,2"}};
  const std::string csv = study_csv(s, outcomes);
  std::istringstream in(csv);
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(in, line))
    lines.push_back(line);
  ASSERT_EQ(lines.size(), 1u + s.runs.size());
  EXPECT_EQ(lines[0], "solver,case,sweeps,particles.spacing,solver.method,model.particle_stress,"
                      "status,peak_force,n_events");
  EXPECT_EQ(lines[1], "psm_fem,dogbone-tension,[],0.004,,,ok,57219.5,");
  EXPECT_EQ(lines[3], "psm,dogbone-tension,,0.004,event-driven,cst-average,ok,6.7e4,143");
  EXPECT_EQ(lines[4], "psm,dogbone-tension,,0.004,event-driven,element,failed,\"1,2\",");
  EXPECT_EQ(lines[2], "psm_fem,dogbone-tension,[],0.002,,,?,,");
}

// shall refuse a malformed studies file with the file, the study and the key in the message
TEST(Studies, MalformedFilesNameTheStudyAndTheKey) {
  EXPECT_NE(load_error("studies: 3\n").find("needs a list 'studies'"), std::string::npos);
  std::string e = load_error(std::string(kStudy) + "    colour: red\n");
  EXPECT_NE(e.find("study 'chain': colour"), std::string::npos) << e;
  e = load_error(std::string(kStudy) + "  - id: chain\n    title: again\n");
  EXPECT_NE(e.find("study 'chain': id: used twice"), std::string::npos) << e;
  std::string bad = kStudy;
  bad.replace(bad.find("solver: psm_fem"), 15, "solver: ansys");
  e = load_error(bad);
  EXPECT_NE(e.find("runs.0.solver: 'ansys' is not a solver"), std::string::npos) << e;
  bad = kStudy;
  bad.replace(bad.find("[\"0.004\", \"0.002\"]"), 18, "[]");
  e = load_error(bad);
  EXPECT_NE(e.find("runs.0.for_each.particles.spacing: must be a non-empty list"),
            std::string::npos)
      << e;
  e = load_error(std::string(kStudy) + "    label: nightly\n");
  EXPECT_NE(e.find("label: 'nightly' (valid: report, full)"), std::string::npos) << e;
  e = load_error(std::string(kStudy) + "    timeout: -1\n");
  EXPECT_NE(e.find("timeout: must be a number of seconds > 0"), std::string::npos) << e;
  bad = kStudy;
  bad.replace(bad.find("    columns"), 36, "");
  e = load_error(bad);
  EXPECT_NE(e.find("columns: missing"), std::string::npos) << e;
}

// shall parse the report's own studies file, and every run of it shall be a valid case with
// valid overrides (the case loader's own validation; the main job runs these)
TEST(Studies, EveryRunOfTheReportsStudiesIsAValidCase) {
  const std::vector<Study> studies = load_studies(PSM_SOURCE_DIR "/reports/studies.yaml");
  ASSERT_FALSE(studies.empty());
  for (const Study& s : studies) {
    EXPECT_FALSE(s.columns.empty()) << s.id;
    ASSERT_FALSE(s.runs.empty()) << s.id;
    for (const RunSpec& r : s.runs) {
      std::vector<cases::Override> overrides;
      for (const auto& [k, v] : r.overrides)
        overrides.push_back({k, v});
      EXPECT_NO_THROW(cases::load_case(PSM_SOURCE_DIR "/cases/" + r.case_name + ".yaml", overrides,
                                       cases::Registries{}))
          << s.id << " " << r.id();
    }
  }
}

// shall declare what the report's shell reads by name (reports/*_section.sh, fig_peak_psi.gp):
// the tables, the fact and the files it pastes and plots; a rename breaks this test, not the report
TEST(Studies, TheReportsSectionsFindWhatTheyRead) {
  const std::vector<Study> studies = load_studies(PSM_SOURCE_DIR "/reports/studies.yaml");
  const auto find = [&](const std::string& id) -> const Study& {
    for (const Study& s : studies)
      if (s.id == id) return s;
    throw std::runtime_error("no study " + id);
  };
  const auto table_names = [](const Study& s) {
    std::vector<std::string> n;
    for (const TableSpec& t : s.tables)
      n.push_back(t.name);
    return n;
  };
  using V = std::vector<std::string>;
  EXPECT_EQ(table_names(find("dogbone-failure")), V({""}));
  EXPECT_TRUE(find("dogbone-failure").curves.has_value());
  EXPECT_EQ(find("dogbone-failure").exports, V({"broken_springs.csv", "particles.csv"}));
  EXPECT_EQ(table_names(find("ucs-failure")), V({"peaks", "psi"}));
  EXPECT_EQ(find("ucs-failure").exports, V({"broken_springs.csv", "particles.csv"}));
  EXPECT_EQ(find("ucs-failure").facts.at(0).name, "fem_peak");
  EXPECT_EQ(table_names(find("dogbone-chain")), V({"chain", "figure"}));
  EXPECT_EQ(table_names(find("ucs-psi")), V({"psi", "ductility"}));
  EXPECT_EQ(table_names(find("dogbone-variants")), V({""}));
  EXPECT_FALSE(find("dogbone-variants").facts.empty());
}

} // namespace
} // namespace psm::verification
