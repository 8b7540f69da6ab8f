// The harness never says "ok" about what it did not compare (issue: harness integrity). Each test
// tampers with a committed baseline or check file, in a temporary folder, and asserts the
// non-zero exit and the message; the runs themselves come from a run store shared by these tests
// (reused when their key matches, so the solver runs once).
#include "verification/src/checks.h"

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace psm::verification {
namespace {

namespace fs = std::filesystem;

const fs::path kTmp = fs::temp_directory_path() / "psm_integrity";
const std::string kStore = (kTmp / "runs").string();
const std::string kCommitted = PSM_SOURCE_DIR "/verification/baselines";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

/// psm_verify ARGS; returns the exit status, output (stdout + stderr) in *out.
int verify(const std::string& args, std::string* out = nullptr) {
  const fs::path log = kTmp / ("out." + std::to_string(::getpid()) + ".txt");
  fs::create_directories(kTmp);
  const int status = std::system(
      (std::string(PSM_VERIFY_EXE) + " " + args + " > " + log.string() + " 2>&1").c_str());
  if (out) *out = slurp(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A baseline folder NAME under the test's own folder, made of committed baseline files.
std::string baseline_from(const std::string& test, const std::string& committed,
                          const std::vector<std::string>& ids) {
  const fs::path dir = kTmp / test / "baselines" / "b";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const std::string& id : ids)
    for (const char* ext : {".yaml", ".curve.csv"})
      if (fs::exists(kCommitted + "/" + committed + "/" + id + ext))
        fs::copy_file(kCommitted + "/" + committed + "/" + id + ext, dir / (id + ext));
  return dir.string();
}

std::string compare(const std::string& test, const std::string& extra = "") {
  return "baseline compare b --baselines " + (kTmp / test / "baselines").string() + " --out " +
         (kTmp / test / "out").string() + " --runs " + kStore + " --reuse " + extra;
}

const std::string kBlock = "psm__elastic-block__model.calibration-exact";
// The rate-free run of the snap-back bar: its tolerances are the tight ones (the explicit run's
// post-peak curve is decided by round-off, and compared loosely: tolerances.yaml).
const std::string kSnapRateFree = "psm__hard-snap-back__solver.method-event-driven";

/// Rewrites the force column of a curve file: f -> scale f (found by its header name).
void scale_force(const fs::path& curve, double scale) {
  std::istringstream in(slurp(curve));
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  int col = 0;
  for (std::istringstream h(line); std::getline(h, line, ',') && line != "force";)
    ++col;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string f, row;
    for (int i = 0; std::getline(fields, f, ','); ++i)
      row += (i ? "," : "") + (i == col ? std::to_string(std::stod(f) * scale) : f);
    out += row + "\n";
  }
  spit(curve, out);
}

// Item 1. Requirement: a curve baseline shall be compared on force against displacement, its
// columns found by name: a force scaled by 1.1, or set to 0, is a regression; reordered columns
// are not.
TEST(Integrity, CurvesAreComparedOnForce) {
  const std::string dir = baseline_from("curve", "failure", {kSnapRateFree});
  std::string out;
  ASSERT_EQ(verify(compare("curve"), &out), 0) << out;
  const fs::path curve = fs::path(dir) / (kSnapRateFree + ".curve.csv");
  const std::string original = slurp(curve);
  scale_force(curve, 1.1);
  EXPECT_EQ(verify(compare("curve"), &out), 1) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("curve \\(relative L2\\) \\|.*REGRESSION"))) << out;
  spit(curve, original);
  scale_force(curve, 0.0);
  EXPECT_EQ(verify(compare("curve"), &out), 1) << out;
  // columns in another order: the same curve
  std::istringstream in(original);
  std::string line, swapped;
  while (std::getline(in, line)) {
    const size_t last = line.rfind(',');
    swapped += line.substr(last + 1) + "," + line.substr(0, last) + "\n";
  }
  spit(curve, swapped);
  EXPECT_EQ(verify(compare("curve"), &out), 0) << out;
}

/// Multiplies quantity `key` of baseline file `yaml` by `scale` (the line "  key: value").
void scale_quantity(const fs::path& yaml, const std::string& key, double scale) {
  std::istringstream in(slurp(yaml));
  std::string line, out;
  bool found = false;
  while (std::getline(in, line)) {
    if (line.rfind("  " + key + ": ", 0) == 0) {
      line = "  " + key + ": " + std::to_string(std::stod(line.substr(key.size() + 4)) * scale);
      found = true;
    }
    out += line + "\n";
  }
  ASSERT_TRUE(found) << key << " not in " << yaml;
  spit(yaml, out);
}

// Requirement: a tolerance rule with `runs_with` shall apply only to the runs whose baseline
// stores every quantity it names (a failure run's looser rules shall not loosen an elastic
// run's); `compare: false` shall list the quantity as not compared, never as ok; a `runs_with`
// that is not a list of names, or `compare: false` with a tolerance, shall be an input error
// naming the file and the rule.
TEST(Integrity, RulesForAKindOfRunApplyToThoseRunsOnly) {
  const std::string dir = baseline_from("kind", "failure", {kSnapRateFree});
  fs::copy_file(kCommitted + "/elastic/" + kBlock + ".yaml", fs::path(dir) / (kBlock + ".yaml"));
  const fs::path tol = kTmp / "kind" / "tolerances.yaml";
  const std::string committed = slurp(PSM_SOURCE_DIR "/verification/tolerances.yaml");
  const std::string rules =
      "rules:\n"
      "  - {match: peak_force, compare: false, runs_with: [broken_springs, peak_force]}\n"
      "  - {match: curve (relative L2), rel: 0.5, runs_with: [broken_springs]}\n"
      "  - {match: reaction_, rel: 0.5, runs_with: [broken_springs]}\n";
  spit(tol, std::regex_replace(committed, std::regex("rules:\n"), rules));
  const std::string with_tol = "--tolerances " + tol.string();
  std::string out;
  ASSERT_EQ(verify(compare("kind", with_tol), &out), 0) << out;
  scale_quantity(fs::path(dir) / (kSnapRateFree + ".yaml"), "peak_force", 1.01);
  scale_force(fs::path(dir) / (kSnapRateFree + ".curve.csv"), 1.1);
  EXPECT_EQ(verify(compare("kind", with_tol), &out), 0) << out; // the failure run's rules
  EXPECT_TRUE(std::regex_search(
      out, std::regex("peak_force \\|[^\n]*\\| - \\| - \\| not compared \\(tolerances.yaml")))
      << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("0 regressions, 1 not compared by rule"))) << out;
  EXPECT_EQ(verify(compare("kind"), &out), 1) << out; // the committed rules: both regressions
  EXPECT_TRUE(std::regex_search(out, std::regex("peak_force \\|.*REGRESSION"))) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("curve \\(relative L2\\) \\|.*REGRESSION"))) << out;
  // The curve by the same rules: not compared where a rule says so.
  spit(tol, std::regex_replace(
                committed, std::regex("rules:\n"),
                "rules:\n  - {match: peak_force, compare: false, runs_with: [broken_springs]}\n"
                "  - {match: curve (relative L2), compare: false, runs_with: [broken_springs]}\n"));
  EXPECT_EQ(verify(compare("kind", with_tol), &out), 0) << out;
  EXPECT_TRUE(std::regex_search(
      out, std::regex("curve \\(relative L2\\) \\|[^\n]*\\| - \\| - \\| not compared")))
      << out;
  spit(tol, std::regex_replace(committed, std::regex("rules:\n"), rules));
  scale_quantity(fs::path(dir) / (kBlock + ".yaml"), "reaction_bottom_y", 1.3);
  EXPECT_EQ(verify(compare("kind", with_tol), &out), 1) << out; // not a run with broken springs
  EXPECT_TRUE(std::regex_search(out, std::regex(kBlock + " \\| reaction_bottom_y \\|.*REGRESSION")))
      << out;
  spit(tol, std::regex_replace(committed, std::regex("rules:\n"),
                               "rules:\n  - {match: peak, rel: 0.5, runs_with: broken_springs}\n"));
  EXPECT_EQ(verify(compare("kind", with_tol), &out), 2) << out;
  EXPECT_NE(out.find(tol.string()), std::string::npos) << out;
  EXPECT_NE(out.find("rules.0.runs_with"), std::string::npos) << out;
  EXPECT_NE(out.find("must be a non-empty list of quantity names"), std::string::npos) << out;
  spit(tol, std::regex_replace(committed, std::regex("rules:\n"),
                               "rules:\n  - {match: peak, compare: false, rel: 1}\n"));
  EXPECT_EQ(verify(compare("kind", with_tol), &out), 2) << out;
  EXPECT_NE(out.find("rules.0: compare: false takes no rel or abs"), std::string::npos) << out;
}

// Item 2. Requirement: a baseline file that does not match its run (edited case, solver or
// overrides, a renamed file, a curve without its file) shall be an input error naming the file;
// a run that now fails, a changed status, a deleted quantity or no quantities shall be
// regressions; a value that is not a number shall be an input error naming the file and key.
TEST(Integrity, UnmatchedBaselinesAreNeverSkipped) {
  std::string out;
  const std::string dir = baseline_from("match", "elastic", {kBlock});
  const fs::path file = fs::path(dir) / (kBlock + ".yaml");
  const std::string original = slurp(file);
  ASSERT_EQ(verify(compare("match"), &out), 0) << out;
  EXPECT_NE(out.find("0 regressions"), std::string::npos) << out;

  spit(file, std::regex_replace(original, std::regex("calibration: exact"), "calibration: paper"));
  EXPECT_EQ(verify(compare("match"), &out), 2) << out;
  EXPECT_NE(out.find(kBlock + ".yaml: its name is not the id"), std::string::npos) << out;

  spit(file, original);
  fs::rename(file, fs::path(dir) / "renamed.yaml");
  EXPECT_EQ(verify(compare("match"), &out), 2) << out;
  EXPECT_NE(out.find("renamed.yaml: its name is not the id"), std::string::npos) << out;
  fs::rename(fs::path(dir) / "renamed.yaml", file);

  EXPECT_EQ(verify(compare("match", "--set material.youngs_modulus=-1"), &out), 1) << out;
  EXPECT_NE(out.find("status ok in"), std::string::npos) << out;
  EXPECT_NE(out.find("now failed"), std::string::npos) << out;

  spit(file, std::regex_replace(original, std::regex("\n  ux_max_diff_rel: [^\n]*"), ""));
  EXPECT_EQ(verify(compare("match"), &out), 1) << out;
  EXPECT_TRUE(std::regex_search(out, std::regex("ux_max_diff_rel.*REGRESSION reported now")))
      << out;

  spit(file, std::regex_replace(original, std::regex("status: ok"), "status: failed"));
  EXPECT_EQ(verify(compare("match"), &out), 1) << out;
  EXPECT_NE(out.find("status failed in"), std::string::npos) << out;

  spit(file, std::regex_replace(original, std::regex("quantities:[\\s\\S]*"), "quantities: {}\n"));
  EXPECT_EQ(verify(compare("match"), &out), 1) << out;
  EXPECT_NE(out.find("stores no quantities"), std::string::npos) << out;

  spit(file, std::regex_replace(original, std::regex("\n  n_particles: [^\n]*"),
                                "\n  n_particles: banana"));
  EXPECT_EQ(verify(compare("match"), &out), 2) << out;
  EXPECT_NE(out.find(kBlock + ".yaml: quantities.n_particles: 'banana' is not a number"),
            std::string::npos)
      << out;

  spit(file, original);
  spit(fs::path(dir) / "orphan.curve.csv", "step,time,displacement,force,broken\n");
  EXPECT_EQ(verify(compare("match"), &out), 2) << out;
  EXPECT_NE(out.find("orphan.curve.csv: a curve without its baseline file"), std::string::npos)
      << out;
}

// Item 3. Requirement: --reuse shall never take a run made without the --set of this call.
TEST(Integrity, ReuseHonoursTheOverrides) {
  baseline_from("reuse", "elastic", {kBlock});
  std::string out;
  ASSERT_EQ(verify(compare("reuse"), &out), 0) << out;
  EXPECT_EQ(verify(compare("reuse", "--set material.youngs_modulus=1e9"), &out), 1) << out;
  EXPECT_NE(out.find("REGRESSION"), std::string::npos) << out;
}

const char* kTwoChecks = R"(checks:
  - id: a
    requirement: u_x shall match the CST
    label: quick
    case: elastic-block
    quantity: ux_max_diff_rel
    expect: {at_most: 1.0e-10}
    source: formula
  - id: b
    requirement: max u_x shall be positive
    label: quick
    case: elastic-block
    quantity: cst_max_abs_ux
    expect: {at_least: 0}
    source: formula
)";

// Item 4. Requirement: a check with two comparisons shall be refused (exit 2) naming both; a range
// is a declared between: [lo, hi], and lo >= hi is refused.
TEST(Integrity, ContradictoryExpectationsAreRefused) {
  const fs::path f = kTmp / "contradict" / "checks.yaml";
  std::string out;
  spit(f, std::regex_replace(kTwoChecks, std::regex("\\{at_most: 1.0e-10\\}"),
                             "{at_most: 1.0e-6, at_least: 1}"));
  EXPECT_EQ(verify("list --checks " + f.string(), &out), 2) << out;
  EXPECT_NE(out.find("check 'a': expect: more than one comparison (at_most, at_least)"),
            std::string::npos)
      << out;
  spit(f,
       std::regex_replace(kTwoChecks, std::regex("\\{at_most: 1.0e-10\\}"), "{between: [1, 0]}"));
  EXPECT_EQ(verify("list --checks " + f.string(), &out), 2) << out;
  EXPECT_NE(out.find("expect.between: lo must be below hi"), std::string::npos) << out;
  spit(f, std::regex_replace(kTwoChecks, std::regex("\\{at_most: 1.0e-10\\}"),
                             "{at_most: 1, rel_tol: 0.1}"));
  EXPECT_EQ(verify("list --checks " + f.string(), &out), 2) << out;
  EXPECT_NE(out.find("expect.rel_tol: only applies to near"), std::string::npos) << out;
  const std::vector<Check> c =
      load_checks((spit(f, std::regex_replace(kTwoChecks, std::regex("\\{at_most: 1.0e-10\\}"),
                                              "{between: [0.01, 0.05]}")),
                   f.string()));
  EXPECT_TRUE(judge(c[0], {{{"ux_max_diff_rel", "0.03"}}}, {}).passed);
  EXPECT_FALSE(judge(c[0], {{{"ux_max_diff_rel", "0.06"}}}, {}).passed);
  EXPECT_FALSE(judge(c[0], {{{"ux_max_diff_rel", "0.001"}}}, {}).passed);
}

const Check& find(const std::vector<Check>& checks, const std::string& id) {
  for (const Check& c : checks)
    if (c.id == id) return c;
  throw std::runtime_error("no check " + id);
}

// Item 5. Requirement: the project's checks shall fail the answers they exist to catch: a bar that
// never cracks (force still at its peak), a paper calibration as exact as the exact one or off by
// far more than the paper's "agreeable".
TEST(Integrity, TheCataloguesChecksHaveTeeth) {
  const std::vector<Check> checks = load_checks(PSM_SOURCE_DIR "/verification/checks.yaml");
  const Check& drop = find(checks, "hard.snap-back.drop-force");
  EXPECT_TRUE(judge(drop, {{{"final_force_ratio", "0.0499"}}}, {}).passed);
  EXPECT_FALSE(judge(drop, {{{"final_force_ratio", "1.0"}}}, {}).passed);
  const Check& ratio = find(checks, "hard.snap-back.drop");
  EXPECT_FALSE(judge(ratio, {{{"final_displacement_ratio", "0.98"}}}, {}).passed);
  const Check& paper = find(checks, "elastic-block.paper-differs-from-cst");
  EXPECT_TRUE(judge(paper, {{{"ux_max_diff_rel", "0.032"}}}, {}).passed);
  EXPECT_FALSE(judge(paper, {{{"ux_max_diff_rel", "1e-5"}}}, {}).passed);
  EXPECT_FALSE(judge(paper, {{{"ux_max_diff_rel", "0.2"}}}, {}).passed);
  const Check& four = find(checks, "table1.paper.within-4-percent");
  std::vector<RunSummary> exact(four.runs.size(), RunSummary{{"E2_error", "1e-13"}});
  EXPECT_FALSE(judge(four, exact, {}).passed);
  // E2 on 2 ranks with a wrong cell-to-triangle map (14 % off), or with CG stopped early
  const Check& np2 = find(checks, "fem.mpi.contrast.2-ranks");
  EXPECT_TRUE(judge(np2, {{{"E2", "4.66636e10"}}}, {RunSummary{{"E2", "4.66636e10"}}}).passed);
  EXPECT_FALSE(judge(np2, {{{"E2", "5.32e10"}}}, {RunSummary{{"E2", "4.66636e10"}}}).passed);
  EXPECT_FALSE(judge(np2, {{{"E2", "4.66637e10"}}}, {RunSummary{{"E2", "4.66636e10"}}}).passed);
  const Check& refused = find(checks, "fem.mpi.failure-refused");
  EXPECT_FALSE(judge(refused, {{{"status", "ok"}, {"peak_force", "75000"}}}, {}).passed);
}

// Item 6. Requirement: a run that two checks need shall be done once per run store: the second
// invocation (or a concurrent one) takes it, and without --reuse it is run again.
TEST(Integrity, OneRunServesEveryCheckThatNeedsIt) {
  const fs::path f = kTmp / "store" / "checks.yaml";
  const std::string store = (kTmp / "store" / "runs").string();
  fs::remove_all(store);
  spit(f, kTwoChecks);
  const std::string common =
      " --checks " + f.string() + " --out " + (kTmp / "store").string() + " --runs " + store;
  std::string out;
  ASSERT_EQ(verify("check a" + common + " --reuse", &out), 0) << out;
  EXPECT_EQ(out.find("(reused)"), std::string::npos) << out;
  ASSERT_EQ(verify("check b" + common + " --reuse", &out), 0) << out;
  EXPECT_NE(out.find("ok (reused) psm__elastic-block"), std::string::npos) << out;
  ASSERT_EQ(verify("check b" + common, &out), 0) << out;
  EXPECT_EQ(out.find("(reused)"), std::string::npos) << out;
  // two at once: one runs, the other waits for it and takes it
  fs::remove_all(store);
  const std::string cmd = std::string(PSM_VERIFY_EXE) + " check a" + common + " --reuse";
  const std::string both = "(" + cmd + " > " + (kTmp / "store" / "1.txt").string() + " 2>&1 & " +
                           cmd + " > " + (kTmp / "store" / "2.txt").string() + " 2>&1; wait)";
  ASSERT_EQ(std::system(both.c_str()), 0);
  const std::string one = slurp(kTmp / "store" / "1.txt"), two = slurp(kTmp / "store" / "2.txt");
  EXPECT_EQ(
      (one.find("(reused)") != std::string::npos) + (two.find("(reused)") != std::string::npos), 1)
      << one << two;
}

// Requirement: psm_verify run shall write the tally the report quotes (checks.tally.md: passed
// of all, and the failed, skipped and not applicable counts) and a checks.md whose run names
// are the solver and the overrides (the case is the check's), while checks.csv keeps the ids.
TEST(Integrity, RunWritesItsTallyAndCompactRunNames) {
  const fs::path dir = kTmp / ("tally-" + std::to_string(::getpid()));
  const fs::path f = dir / "checks.yaml";
  spit(f, std::regex_replace(std::string(kTwoChecks), std::regex("\\{at_least: 0\\}"),
                             "{at_least: 1.0}") + // b now fails (u_x is far below 1 m)
              "  - id: c\n    requirement: E2 shall be set\n    label: quick\n"
              "    case: elastic-block\n    set: {model.calibration: paper}\n"
              "    quantity: cst_max_abs_ux\n    expect: {at_least: 0}\n    source: formula\n");
  std::string out;
  EXPECT_EQ(verify("run --checks " + f.string() + " --out " + (dir / "out").string() + " --runs " +
                       (dir / "runs").string(),
                   &out),
            1)
      << out;
  EXPECT_EQ(slurp(dir / "out" / "checks.tally.md"),
            "**2 of 3 passed** (1 failed, 0 skipped, 0 not applicable)\n");
  const std::string md = slurp(dir / "out" / "checks.md"), csv = slurp(dir / "out" / "checks.csv");
  EXPECT_EQ(md.find("psm__elastic-block"), std::string::npos) << md;
  EXPECT_NE(md.find("psm: ux_max_diff_rel"), std::string::npos) << md;
  EXPECT_NE(md.find("psm model.calibration-paper: cst_max_abs_ux"), std::string::npos) << md;
  EXPECT_NE(csv.find("psm__elastic-block__model.calibration-paper"), std::string::npos) << csv;
  fs::remove_all(dir);
}

// Item 7. Requirement: bad options and inputs shall exit 2 with a message naming the option or
// file, the key and the value.
TEST(Integrity, BadOptionsAndInputsNameWhatIsWrong) {
  std::string out;
  for (const char* jobs : {"abc", "0", "-3", "2.5"}) {
    EXPECT_EQ(verify(std::string("list --jobs ") + jobs, &out), 2) << out;
    EXPECT_NE(out.find(std::string("--jobs ") + jobs + ": must be a whole number from 1 to 64"),
              std::string::npos)
        << out;
  }
  EXPECT_EQ(verify("list --checks /nonexistent/checks.yaml", &out), 2) << out;
  EXPECT_NE(out.find("--checks /nonexistent/checks.yaml: no such file"), std::string::npos) << out;
  EXPECT_EQ(verify("list --checks " + fs::temp_directory_path().string(), &out), 2) << out;
  EXPECT_NE(out.find(": not a file"), std::string::npos) << out;
  const fs::path f = kTmp / "inputs" / "checks.yaml";
  spit(f, std::regex_replace(kTwoChecks, std::regex("\\{at_most: 1.0e-10\\}"),
                             "{greater_than: 1, reference: elastic-block}"));
  EXPECT_EQ(verify("list --checks " + f.string(), &out), 2) << out;
  EXPECT_NE(out.find("check 'a': expect.reference: must be a run, a map {case: ..."),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("got 'elastic-block'"), std::string::npos) << out;
}

bool process_with_argument_alive(const std::string& text) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string cmdline = slurp(e.path() / "cmdline");
    std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
    const std::string stat = slurp(e.path() / "stat");
    const bool zombie = stat.find(") Z ") != std::string::npos;
    if (!zombie && cmdline.find(text) != std::string::npos &&
        cmdline.find("psm_verify") == std::string::npos)
      return true;
  }
  return false;
}

/// Starts psm_verify on a run that takes minutes, waits until its solver child is running,
/// sends `sig` to psm_verify; returns whether the child was gone within 5 s.
bool child_dies_with_the_harness(int sig, int* harness_status, std::string* outcome) {
  const std::string test = sig == SIGKILL ? "kill" : "term";
  const fs::path f = kTmp / test / "checks.yaml";
  const std::string store = (kTmp / test / "runs").string();
  fs::remove_all(store);
  spit(f, std::regex_replace(
              kTwoChecks, std::regex("case: elastic-block\n    quantity: ux_max_diff_rel"),
              "case: five-distributions\n    set: {solver.method: explicit, particles.spacing: "
              "\"0.001\", solver.explicit.tolerance: \"1e-15\", solver.explicit.max_steps: "
              "\"1e9\"}\n    quantity: explicit_vs_static"));
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string log = (kTmp / test / "log.txt").string();
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "w", stderr);
    ::execl(PSM_VERIFY_EXE, PSM_VERIFY_EXE, "check", "a", "--checks", f.c_str(), "--out",
            (kTmp / test).c_str(), "--runs", store.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (!process_with_argument_alive(store) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(process_with_argument_alive(store)) << "the solver never started";
  ::kill(pid, sig);
  ::waitpid(pid, harness_status, 0);
  const auto t1 = std::chrono::steady_clock::now();
  while (process_with_argument_alive(store) &&
         std::chrono::steady_clock::now() - t1 < std::chrono::seconds(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // The run's folder holds outcome.yaml; the solver's own temporary folder beside it does not
  // (directory order is arbitrary: reading every folder made this test flaky).
  for (const auto& e : fs::directory_iterator(store))
    if (e.is_directory() && fs::exists(e.path() / "outcome.yaml"))
      *outcome = slurp(e.path() / "outcome.yaml");
  return !process_with_argument_alive(store);
}

// Item 7. Requirement: ending psm_verify (SIGTERM, or SIGKILL which it cannot catch) shall end the
// solver it started; on SIGTERM the run shall be recorded as interrupted and psm_verify shall die
// of the signal (never exit 0).
TEST(Integrity, ChildrenEndWithTheHarness) {
  int status = 0;
  std::string outcome;
  EXPECT_TRUE(child_dies_with_the_harness(SIGTERM, &status, &outcome));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_NE(outcome.find("status: interrupted"), std::string::npos) << outcome;
  EXPECT_TRUE(child_dies_with_the_harness(SIGKILL, &status, &outcome));
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
}

// Item 8. Requirement: without the FEM, a check or baseline that needs psm_fem shall be reported
// as skipped (exit 77, CTest's SKIP_RETURN_CODE), never as passed.
TEST(Integrity, ChecksWithoutTheFemAreSkipped) {
  std::string out;
  EXPECT_EQ(verify("check hard.snap-back.fem --without-fem --out " + (kTmp / "nofem").string() +
                       " --runs " + kStore,
                   &out),
            77)
      << out;
  EXPECT_NE(out.find("SKIP hard.snap-back.fem: psm_fem is not built"), std::string::npos) << out;
  EXPECT_NE(out.find("0 passed, 0 failed, 1 skipped"), std::string::npos) << out;
  EXPECT_EQ(verify("baseline compare failure --solver psm_fem --without-fem --out " +
                       (kTmp / "nofem").string() + " --runs " + kStore,
                   &out),
            77)
      << out;
  EXPECT_NE(out.find("baseline runs not compared"), std::string::npos) << out;
  const fs::path f = kTmp / "nofem" / "tests.cmake";
  ASSERT_EQ(verify("ctest-file " + f.string() + " --out " + (kTmp / "nofem").string()), 0);
  EXPECT_NE(slurp(f).find("check.hard.snap-back.fem"), std::string::npos);
  EXPECT_NE(slurp(f).find("SKIP_RETURN_CODE 77"), std::string::npos);
}

const char* kRanksCheck = R"(checks:
  - id: np
    requirement: the FEM shall report the ranks it ran on
    label: quick
    case: five-distributions
    solver: psm_fem
    set: {particles.spacing: "0.004", fem.linear_solver: cg-amg}
    ranks: 2
    quantity: n_ranks
    expect: {between: [1.5, 2.5]}
    source: summary.json
  - id: stated-none
    requirement: the FEM shall run on the ranks of --ranks where the check states none
    label: quick
    case: five-distributions
    solver: psm_fem
    set: {particles.spacing: "0.004", fem.linear_solver: cg-amg}
    quantity: n_ranks
    expect: {between: [3.5, 4.5]}
    source: summary.json
)";

// Item 9. Requirement: a check's `ranks: N` shall run psm_fem through mpirun on N ranks, N part of
// the run's folder name and key (a run on 2 ranks is never reused for one on 4, nor for the
// serial run); --ranks N shall set the ranks of the psm_fem runs whose check states none and
// leave those that state theirs; a bad --ranks exits 2 naming the option and the valid range.
TEST(Integrity, RunsOnMpiRanksAreTheirOwnRuns) {
  std::string out;
  for (const char* bad : {"0", "65", "1.5", "x"}) {
    EXPECT_EQ(verify(std::string("list --ranks ") + bad, &out), 2) << out;
    EXPECT_NE(out.find(std::string("--ranks '") + bad + "' (valid: a whole number from 1 to 64)"),
              std::string::npos)
        << out;
  }
#if !PSM_HAVE_FEM || !defined(PSM_MPIEXEC)
  GTEST_SKIP() << "needs psm_fem and mpirun";
#else
  const fs::path f = kTmp / "ranks" / "checks.yaml";
  const std::string store = (kTmp / "ranks" / "runs").string();
  fs::remove_all(store);
  spit(f, kRanksCheck);
  const std::string common =
      " --checks " + f.string() + " --out " + (kTmp / "ranks").string() + " --runs " + store;
  ASSERT_EQ(verify("check np" + common + " --reuse", &out), 0) << out;
  const std::string id = "psm_fem__five-distributions__particles.spacing-0.004__fem.linear_solver-"
                         "cg-amg";
  EXPECT_NE(slurp(fs::path(store) / (id + "__ranks-2") / "run.key").find("ranks 2\nlauncher "),
            std::string::npos);
  // --ranks 4 leaves the check's own 2 (reused), and runs the other check on 4
  ASSERT_EQ(verify("check np" + common + " --reuse --ranks 4", &out), 0) << out;
  EXPECT_NE(out.find("ok (reused) " + id + "__ranks-2"), std::string::npos) << out;
  ASSERT_EQ(verify("check stated-none" + common + " --reuse --ranks 4", &out), 0) << out;
  EXPECT_NE(out.find("ok " + id + "__ranks-4"), std::string::npos) << out;
  // without --ranks the same check runs serially: n_ranks is absent, so it fails (not reused)
  EXPECT_EQ(verify("check stated-none" + common + " --reuse", &out), 1) << out;
  EXPECT_NE(out.find("n_ranks = missing"), std::string::npos) << out;
  // --ranks 1 is the serial run itself (reused)
  EXPECT_EQ(verify("check stated-none" + common + " --reuse --ranks 1", &out), 1) << out;
  EXPECT_NE(out.find("ok (reused) " + id + "\n"), std::string::npos) << out;
  // a baseline holds the runs as their checks state them
  EXPECT_EQ(
      verify("baseline save x --ranks 2 --baselines " + (kTmp / "ranks").string() + common, &out),
      2)
      << out;
  EXPECT_NE(out.find("no --ranks"), std::string::npos) << out;
#endif
}

// Item 9. Requirement: a run on MPI ranks over its timeout shall end with every rank (mpirun
// puts each rank in a process group of its own), recorded as a timeout.
TEST(Integrity, ARunOnRanksOverItsTimeoutEndsEveryRank) {
#if !PSM_HAVE_FEM || !defined(PSM_MPIEXEC)
  GTEST_SKIP() << "needs psm_fem and mpirun";
#else
  const fs::path f = kTmp / "ranks-timeout" / "checks.yaml";
  const std::string store = (kTmp / "ranks-timeout" / "runs").string();
  fs::remove_all(store);
  // 5e5 dofs: tens of seconds on 2 ranks, killed after 2
  spit(f, std::regex_replace(std::string(kRanksCheck), std::regex("particles.spacing: \"0.004\""),
                             "particles.spacing: \"0.0004\""));
  std::string text = slurp(f);
  text = std::regex_replace(text, std::regex("    source: summary.json\n"),
                            "    source: summary.json\n    timeout: 2\n");
  spit(f, text);
  std::string out;
  EXPECT_EQ(verify("check np --checks " + f.string() + " --out " +
                       (kTmp / "ranks-timeout").string() + " --runs " + store,
                   &out),
            1)
      << out;
  EXPECT_NE(out.find("timeout"), std::string::npos) << out;
  const auto t0 = std::chrono::steady_clock::now();
  while (process_with_argument_alive(store) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(process_with_argument_alive(store)) << "a rank outlived its run";
  EXPECT_NE(slurp(fs::path(store) /
                  "psm_fem__five-distributions__particles.spacing-0.0004__fem."
                  "linear_solver-cg-amg__ranks-2" /
                  "outcome.yaml")
                .find("status: timeout"),
            std::string::npos);
#endif
}

} // namespace
} // namespace psm::verification
