// The harness itself: checks are parsed strictly, judged right, and a change of the method is
// caught by `baseline compare`.
#include "verification/src/baseline.h"
#include "verification/src/checks.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace psm::verification {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  // Unique to this process: CTest runs the tests of this file as parallel processes.
  const fs::path p =
      fs::temp_directory_path() / ("psm_verify_test_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string load_error(const std::string& text) {
  try {
    load_checks(write_temp("c.yaml", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

const char* kValid = R"(checks:
  - id: a
    requirement: x shall be small
    label: quick
    case: five-distributions
    quantity: E2_error
    expect: {at_most: 1.0e-6}
    source: formula
)";

// Requirement: a malformed check shall be rejected naming the check and the key.
TEST(Checks, MalformedChecksAreRejected) {
  EXPECT_EQ(load_error(kValid), "");
  std::string t = kValid;
  EXPECT_NE(
      load_error(std::string(kValid) + "    colour: red\n").find("check 'a': colour: unknown key"),
      std::string::npos);
  EXPECT_NE(load_error(std::regex_replace(t, std::regex("shall be"), "is")).find("requirement"),
            std::string::npos);
  EXPECT_NE(load_error(std::regex_replace(t, std::regex("quick"), "slow")).find("label"),
            std::string::npos);
  EXPECT_NE(load_error(std::regex_replace(t, std::regex("at_most: 1.0e-6"), "near: 1"))
                .find("near needs rel_tol"),
            std::string::npos);
  EXPECT_NE(load_error(std::regex_replace(t, std::regex("1.0e-6"), "small")).find("not a number"),
            std::string::npos);
}

// Requirement: the judge shall pass values inside the bound, fail values outside it, and fail a
// run that produced no value.
TEST(Checks, JudgeComparesAndFailsMissingValues) {
  std::vector<Check> c = load_checks(write_temp("c.yaml", kValid));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_TRUE(judge(c[0], {{{"E2_error", "1e-7"}}}, std::vector<RunSummary>{}).passed);
  EXPECT_FALSE(judge(c[0], {{{"E2_error", "2e-6"}}}, std::vector<RunSummary>{}).passed);
  const Verdict missing =
      judge(c[0], {{{"status", "failed"}, {"error", "boom"}}}, std::vector<RunSummary>{});
  EXPECT_FALSE(missing.passed);
  EXPECT_NE(missing.detail.find("boom"), std::string::npos);

  const std::string near = std::regex_replace(
      std::string(kValid), std::regex("\\{at_most: 1.0e-6\\}"), "{near: 10.392e6, rel_tol: 0.005}");
  c = load_checks(write_temp("n.yaml", near));
  EXPECT_TRUE(judge(c[0], {{{"E2_error", "10.40e6"}}}, std::vector<RunSummary>{}).passed);
  EXPECT_FALSE(judge(c[0], {{{"E2_error", "10.50e6"}}}, std::vector<RunSummary>{}).passed);
}

// Requirement: a check that expects a guard to fire shall pass only when the run failed with
// that message.
TEST(Checks, ExpectedFailures) {
  const std::string text = std::regex_replace(
      std::string(kValid), std::regex("\\{at_most: 1.0e-6\\}"), "{fails_with: unstable at step}");
  const std::vector<Check> c = load_checks(write_temp("f.yaml", text));
  EXPECT_TRUE(judge(c[0], {{{"status", "failed"}, {"error", "psm: x: unstable at step 100"}}},
                    std::vector<RunSummary>{})
                  .passed);
  EXPECT_FALSE(
      judge(c[0], {{{"status", "failed"}, {"error", "psm: x: other"}}}, std::vector<RunSummary>{})
          .passed);
  EXPECT_FALSE(
      judge(c[0], {{{"status", "ok"}, {"E2_error", "0"}}}, std::vector<RunSummary>{}).passed);
}

// Requirement: an ordering check shall compare against its reference run.
TEST(Checks, OrderingAgainstAReference) {
  const std::string text = std::regex_replace(
      std::string(kValid), std::regex("\\{at_most: 1.0e-6\\}"),
      "{greater_than: 1.0, reference: {case: dogbone, solver: psm_fem}, reference_quantity: peak}");
  const std::vector<Check> c = load_checks(write_temp("o.yaml", text));
  ASSERT_TRUE(c[0].expect.reference);
  EXPECT_EQ(c[0].expect.reference->solver, "psm_fem");
  EXPECT_TRUE(judge(c[0], {{{"E2_error", "3"}}}, {RunSummary{{"peak", "2"}}}).passed);
  EXPECT_FALSE(judge(c[0], {{{"E2_error", "1"}}}, {RunSummary{{"peak", "2"}}}).passed);
  EXPECT_FALSE(judge(c[0], {{{"E2_error", "3"}}}, {RunSummary{}}).passed);
  // With for_each, each run is compared with the reference of the same variant.
  const std::string each =
      std::regex_replace(text, std::regex("quantity: E2_error"),
                         "for_each: {particles.distribution: [hex, grid]}\n    quantity: E2_error");
  const std::vector<Check> e = load_checks(write_temp("e.yaml", each));
  ASSERT_EQ(e[0].references.size(), 2u);
  EXPECT_EQ(e[0].references[1].overrides.back().second, "grid");
  EXPECT_EQ(e[0].references[1].solver, "psm_fem");
}

// Requirement: a run's MPI ranks (`ranks:`) shall be a whole number from 1 to 64, of psm_fem
// only, and part of the run's id from 2 ranks on (one rank is the serial run, the same id).
TEST(Checks, RanksAreValidatedAndPartOfTheRunId) {
  const std::string fem = std::regex_replace(std::string(kValid), std::regex("    quantity"),
                                             "    solver: psm_fem\n    ranks: 2\n    quantity");
  std::vector<Check> c = load_checks(write_temp("r.yaml", fem));
  ASSERT_EQ(c[0].runs.size(), 1u);
  EXPECT_EQ(c[0].runs[0].ranks, 2);
  EXPECT_EQ(c[0].runs[0].id(), "psm_fem__five-distributions__ranks-2");
  RunSpec one = c[0].runs[0], none = c[0].runs[0];
  one.ranks = 1, none.ranks = 0;
  EXPECT_EQ(one.id(), "psm_fem__five-distributions");
  EXPECT_EQ(none.id(), one.id());
  for (const char* bad : {"0", "65", "2.5", "two", "-1"}) {
    const std::string e =
        load_error(std::regex_replace(fem, std::regex("ranks: 2"), std::string("ranks: ") + bad));
    EXPECT_NE(
        e.find("check 'a': ranks: '" + std::string(bad) + "' (valid: a whole number from 1 to 64)"),
        std::string::npos)
        << e;
  }
  EXPECT_NE(load_error(std::regex_replace(fem, std::regex("ranks: 2"), "ranks: [2, 4]"))
                .find("check 'a': ranks: expected text, got a list"),
            std::string::npos);
  EXPECT_NE(load_error(std::regex_replace(fem, std::regex("solver: psm_fem"), "solver: psm"))
                .find("check 'a': ranks: only a solver with mpi: true in " PSM_SOURCE_DIR
                      "/verification/solvers.yaml runs on MPI ranks (psm has not)"),
            std::string::npos);
  // a reference run states its own ranks; the check's ranks are not the reference's
  const std::string ref = std::regex_replace(
      fem, std::regex("\\{at_most: 1.0e-6\\}"),
      "{near: reference, rel_tol: 1.0e-9, reference: {case: five-distributions, solver: psm_fem, "
      "ranks: 4}}");
  c = load_checks(write_temp("rr.yaml", ref));
  ASSERT_EQ(c[0].references.size(), 1u);
  EXPECT_EQ(c[0].references[0].ranks, 4);
  const std::string serial_ref = std::regex_replace(ref, std::regex(", ranks: 4"), "");
  c = load_checks(write_temp("rs.yaml", serial_ref));
  EXPECT_EQ(c[0].references[0].ranks, 0);
  EXPECT_EQ(c[0].runs[0].ranks, 2);
}

// Requirement: the project's own checks file shall load, every check with a requirement and a
// source, and every check's case shall exist.
TEST(Checks, TheCatalogueOfChecksLoads) {
  const std::vector<Check> checks = load_checks(PSM_SOURCE_DIR "/verification/checks.yaml");
  EXPECT_GE(checks.size(), 5u);
  for (const Check& c : checks) {
    EXPECT_FALSE(c.source.empty()) << c.id;
    for (const RunSpec& r : c.runs)
      EXPECT_TRUE(fs::exists(PSM_SOURCE_DIR "/cases/" + r.case_name + ".yaml")) << c.id;
  }
}

int run(const std::string& args, std::string* output = nullptr) {
  const std::string out = (fs::temp_directory_path() / "psm_verify_test_out.txt").string();
  const int status =
      std::system((std::string(PSM_VERIFY_EXE) + " " + args + " > " + out + " 2>&1").c_str());
  if (output) {
    std::ifstream in(out);
    std::stringstream s;
    s << in.rdbuf();
    *output = s.str();
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Requirement: `baseline compare` shall pass an unchanged method and catch a deliberate change
// of the method (the calibration switched from exact to paper) with a non-zero exit.
TEST(Baseline, ADeliberateChangeOfTheMethodIsCaught) {
  const fs::path tmp = fs::temp_directory_path() / "psm_verify_baseline_test";
  fs::remove_all(tmp);
  const std::string common = " --baselines " + (tmp / "baselines").string() + " --out " +
                             (tmp / "runs").string() + " --jobs 2";
  std::string out;
  ASSERT_EQ(run("baseline save block --select elastic-block.exact" + common, &out), 0) << out;
  EXPECT_EQ(run("baseline compare block" + common, &out), 0) << out;
  EXPECT_NE(out.find("0 regressions"), std::string::npos) << out;
  EXPECT_EQ(run("baseline compare block --set model.calibration=paper" + common, &out), 1) << out;
  EXPECT_NE(out.find("ux_max_diff_rel"), std::string::npos) << out;
  EXPECT_NE(out.find("REGRESSION"), std::string::npos) << out;
}

} // namespace
} // namespace psm::verification
