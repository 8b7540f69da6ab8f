// The solver contract (docs/solver-contract.md): the summary's JSON Schema and its validator, the
// solver registry (placeholders, features, availability), and psm_verify's use of them: a
// summary that does not validate is a failed run naming the key, a solver lacking a case's
// feature is "not applicable", an unknown placeholder is an input error (exit 2).
#include "verification/src/solvers.h"
#include "verification/src/studies.h"
#include "verification/src/summary_schema.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace psm::verification {
namespace {

namespace fs = std::filesystem;

const fs::path kTmp = fs::temp_directory_path() / ("psm_contract_" + std::to_string(::getpid()));
const std::string kSchema = PSM_SOURCE_DIR "/docs/summary.schema.json";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string spit(const std::string& name, const std::string& text) {
  fs::create_directories(kTmp);
  std::ofstream(kTmp / name) << text;
  return (kTmp / name).string();
}

int verify(const std::string& args, std::string* out) {
  const fs::path log = kTmp / "verify.txt";
  fs::create_directories(kTmp);
  const int status = std::system(
      (std::string(PSM_VERIFY_EXE) + " " + args + " > " + log.string() + " 2>&1").c_str());
  *out = slurp(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// A summary with every required key of the schema, as a solver writes it.
std::string good_summary(const std::string& replace_key = "", const std::string& with = "") {
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"status", "\"ok\""},
      {"case", "\"five-distributions\""},
      {"variant", "\"base\""},
      {"solver_code", "\"particle-spring\""},
      {"build", "\"commit x\""},
      {"method", "\"static\""},
      {"plane_state", "\"plane-strain\""},
      {"n_particles", "12"},
      {"n_triangles", "14"},
      {"setup_seconds", "0.1"},
      {"solve_seconds", "0.2"},
      {"wall_seconds", "0.3"},
      {"E2", "4.01e10"},
      {"explicit_converged", "true"}};
  std::string s = "{\n";
  bool first = true;
  for (const auto& [k, v] : keys) {
    if (k == replace_key && with.empty()) continue; // dropped
    s += std::string(first ? "" : ",\n") + "  \"" + k + "\": " + (k == replace_key ? with : v);
    first = false;
  }
  return s + "\n}\n";
}

std::vector<std::string> violations(const std::string& summary) {
  const SummarySchema schema = load_summary_schema(kSchema);
  return validate_summary(schema, read_typed_summary(spit("summary.json", summary)));
}

TEST(SummarySchema, AcceptsWhatTheSolversWrite) {
  EXPECT_TRUE(violations(good_summary()).empty()) << violations(good_summary())[0];
  EXPECT_TRUE(violations(good_summary("E2", "null")).empty()); // a number that is not finite
}

TEST(SummarySchema, RejectsAMissingKeyNamingIt) {
  const std::vector<std::string> v = violations(good_summary("build"));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("missing required key 'build'"), std::string::npos) << v[0];
}

TEST(SummarySchema, RejectsAMistypedKeyNamingIt) {
  std::vector<std::string> v = violations(good_summary("n_particles", "\"12\""));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("key 'n_particles': expected integer, got string \"12\""), std::string::npos)
      << v[0];
  v = violations(good_summary("n_particles", "12.5"));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("'n_particles'"), std::string::npos) << v[0];
  v = violations(good_summary("E2", "\"40 GPa\""));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("key 'E2': expected number or null"), std::string::npos) << v[0];
  v = violations(good_summary("status", "\"fine\""));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("key 'status'"), std::string::npos) << v[0];
  v = violations(good_summary("wall_seconds", "-1"));
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("key 'wall_seconds': -1 is below the minimum"), std::string::npos) << v[0];
}

TEST(SummarySchema, RefusesAKeywordItDoesNotCheck) {
  const std::string bad = spit("bad.schema.json", R"({"type": "object", "required": ["a"],
    "properties": {"a": {"type": "number", "maximum": 3}}})");
  try {
    load_summary_schema(bad);
    FAIL() << "a schema with 'maximum' was accepted: it would not be checked";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("maximum"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

const char* kRegistry = R"(solvers:
  - name: psm
    command: ["{build}/solver/psm", run, "{case}", --out, "{out}", --threads, "{threads}", "{set}"]
    features: [elastic, failure, displacement-control, inclusions, cst-comparison]
  - name: ghost
    command: [/bin/true, "--in={case}"]
    requires: [no-such-program-psm-contract]
    features: [elastic]
)";

TEST(SolverRegistry, ExpandsTheTemplate) {
  const SolverRegistry r = load_solver_registry(spit("solvers.yaml", kRegistry));
  ASSERT_EQ(r.names(), "psm, ghost");
  const std::vector<std::string> args =
      expand_command(*r.find("psm"), {"/b", "/c/x.yaml", "/o", 1, {{"a.b", "1"}, {"c", "[0,1]"}}});
  const std::vector<std::string> expected = {"/b/solver/psm", "run", "/c/x.yaml", "--out", "/o",
                                             "--threads",     "1",   "--set",     "a.b=1", "--set",
                                             "c=[0,1]"};
  EXPECT_EQ(args, expected);
  EXPECT_EQ(expand_command(*r.find("ghost"), {"/b", "/c/x.yaml", "/o", 1, {}})[1],
            "--in=/c/x.yaml");
  EXPECT_EQ(unavailable_reason(*r.find("ghost"), "/b"),
            "no-such-program-psm-contract not found on PATH");
  EXPECT_EQ(unavailable_reason(*r.find("psm"), "/b"), "");
}

TEST(SolverRegistry, UnknownPlaceholderIsAnInputError) {
  std::string text = kRegistry;
  text.replace(text.find("\"{out}\""), 7, "\"{output}\"");
  const std::string file = spit("solvers.yaml", text);
  try {
    load_solver_registry(file);
    FAIL() << "{output} accepted";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(file), std::string::npos) << m;
    EXPECT_NE(m.find("solver 'psm'"), std::string::npos) << m;
    EXPECT_NE(m.find("command.4"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown placeholder {output}"), std::string::npos) << m;
    EXPECT_NE(m.find("valid: build, case, out, threads, set"), std::string::npos) << m;
  }
  // psm_verify: exit 2, the same message.
  std::string out;
  EXPECT_EQ(verify("list --solvers " + file, &out), 2) << out;
  EXPECT_NE(out.find("unknown placeholder {output}"), std::string::npos) << out;
}

TEST(SolverRegistry, OtherInputErrors) {
  const auto error_of = [](const std::string& text) {
    try {
      load_solver_registry(spit("solvers.yaml", text));
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  std::string t = kRegistry;
  EXPECT_NE(error_of(t.replace(t.find("[elastic]\n"), 9, "[elastc]"))
                .find("'elastc' is not a case feature"),
            std::string::npos);
  t = kRegistry;
  EXPECT_NE(error_of(t.replace(t.find("\"{set}\""), 7, "\"x{set}\""))
                .find("{set} must be an argument of its own"),
            std::string::npos);
  t = kRegistry;
  EXPECT_NE(error_of(t.replace(t.find("name: ghost"), 11, "name: psm")).find("used twice"),
            std::string::npos);
  t = kRegistry;
  EXPECT_NE(error_of(t.replace(t.find("requires:"), 9, "require:")).find("require"),
            std::string::npos);
}

TEST(SolverRegistry, CaseFeatures) {
  const std::string cases = PSM_SOURCE_DIR "/cases/";
  EXPECT_EQ(case_features(cases + "five-distributions.yaml", {}),
            std::vector<std::string>{"elastic"});
  const std::vector<std::string> dogbone = case_features(cases + "dogbone-tension.yaml", {});
  EXPECT_EQ(dogbone[0], "failure");
  EXPECT_NE(std::find(dogbone.begin(), dogbone.end(), "displacement-control"), dogbone.end());
  const std::vector<std::string> inclusion =
      case_features(cases + "hard-stiffness-contrast.yaml", {});
  EXPECT_NE(std::find(inclusion.begin(), inclusion.end(), "inclusions"), inclusion.end());
}

/// A registry with a fake solver (a shell line writing `summary` into the run folder) and a
/// checks file with one check on it.
std::string fake_setup(const std::string& summary, const std::string& features,
                       const std::string& check_case, std::string* checks) {
  const std::string sfile = spit("summary.in.json", summary);
  const std::string registry =
      spit("fake-solvers.yaml",
           std::string(kRegistry) + "  - name: fake\n    command: [/bin/sh, -c, 'cp " + sfile +
               " \"$0\"/summary.json', \"{out}\"]\n    features: " + features + "\n");
  *checks = spit("fake-checks.yaml", R"(checks:
  - id: fake.e2
    requirement: the fake solver shall report E2
    label: quick
    source: test_contract.cpp
    case: )" + check_case + R"(
    solver: fake
    quantity: E2
    expect: {between: [4.0e10, 4.1e10]}
)");
  return registry;
}

TEST(PsmVerify, ASummaryThatDoesNotValidateIsAFailedRunNamingTheKey) {
  std::string checks, out;
  std::string registry =
      fake_setup(good_summary("n_triangles", "\"14\""), "[elastic]", "five-distributions", &checks);
  const std::string dirs = " --out " + (kTmp / "v1").string();
  EXPECT_EQ(verify("check fake.e2 --checks " + checks + " --solvers " + registry + dirs, &out), 1)
      << out;
  EXPECT_NE(out.find("does not validate"), std::string::npos) << out;
  EXPECT_NE(out.find("key 'n_triangles': expected integer, got string \"14\""), std::string::npos)
      << out;
  registry = fake_setup(good_summary("solve_seconds"), "[elastic]", "five-distributions", &checks);
  EXPECT_EQ(verify("check fake.e2 --checks " + checks + " --solvers " + registry + dirs, &out), 1)
      << out;
  EXPECT_NE(out.find("missing required key 'solve_seconds'"), std::string::npos) << out;
  // The same with a valid summary passes: the failure above is the schema's.
  registry = fake_setup(good_summary(), "[elastic]", "five-distributions", &checks);
  EXPECT_EQ(verify("check fake.e2 --checks " + checks + " --solvers " + registry + dirs, &out), 0)
      << out;
}

TEST(PsmVerify, ASolverLackingAFeatureIsNotApplicable) {
  std::string checks, out;
  const std::string registry = fake_setup(good_summary(), "[elastic]", "dogbone-tension", &checks);
  EXPECT_EQ(verify("check fake.e2 --checks " + checks + " --solvers " + registry + " --out " +
                       (kTmp / "v2").string(),
                   &out),
            77)
      << out;
  EXPECT_NE(out.find("N/A  fake.e2: not applicable: fake does not support failure, "
                     "displacement-control"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("0 passed, 0 failed, 0 skipped, 1 not applicable"), std::string::npos) << out;
  EXPECT_NE(slurp(kTmp / "v2" / "fake.e2" / "checks.md").find("| n/a |"), std::string::npos);
}

TEST(PsmVerify, ASolverWhoseProgramIsMissingIsSkipped) {
  std::string checks, out;
  std::string registry = fake_setup(good_summary(), "[elastic]", "five-distributions", &checks);
  std::string text = slurp(checks);
  text.replace(text.find("solver: fake"), 12, "solver: ghost");
  spit("fake-checks.yaml", text);
  EXPECT_EQ(verify("check fake.e2 --checks " + checks + " --solvers " + registry + " --out " +
                       (kTmp / "v3").string(),
                   &out),
            77)
      << out;
  EXPECT_NE(out.find("SKIP fake.e2: ghost is not available: no-such-program-psm-contract not "
                     "found on PATH"),
            std::string::npos)
      << out;
}

TEST(PsmVerify, KeysEachCheckNeeds) {
  std::string checks, out;
  const std::string registry =
      fake_setup(good_summary(), "[elastic]", "five-distributions", &checks);
  EXPECT_EQ(verify("keys --checks " + checks + " --solvers " + registry, &out), 0) << out;
  EXPECT_NE(out.find("| fake.e2 | fake | status | required |"), std::string::npos) << out;
  EXPECT_NE(out.find("| fake.e2 | fake | E2 | optional |"), std::string::npos) << out;
  // The committed checks: every check names its keys, each declared or marked as a solver's own.
  EXPECT_EQ(verify("keys", &out), 0) << out;
  EXPECT_NE(out.find("| lammps.five-distributions.E2 | lammps | E2 | optional |"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("| lammps.five-distributions.E2 | psm (reference) | E2 | optional |"),
            std::string::npos)
      << out;
}

// The report's LAMMPS study (reports/lammps_section.sh) names cases that exist and solvers of
// the registry, and puts LAMMPS beside psm's dem-normal on every distribution and spacing.
TEST(PsmVerify, TheLammpsStudyOfTheReport) {
  const std::vector<Study> studies = load_studies(PSM_SOURCE_DIR "/reports/studies_lammps.yaml");
  ASSERT_EQ(studies.size(), 1u);
  size_t n_lammps = 0, n_dem_normal = 0;
  for (const RunSpec& r : studies[0].runs) {
    EXPECT_TRUE(fs::exists(PSM_SOURCE_DIR "/cases/" + r.case_name + ".yaml")) << r.id();
    EXPECT_NE(solver_registry().find(r.solver), nullptr) << r.id();
    const bool dem_normal =
        std::find(r.overrides.begin(), r.overrides.end(),
                  std::pair<std::string, std::string>("model.calibration", "dem-normal")) !=
        r.overrides.end();
    n_lammps += r.solver == "lammps";
    n_dem_normal += r.solver == "psm" && dem_normal;
  }
  EXPECT_EQ(n_lammps, 10u);
  EXPECT_EQ(n_dem_normal, n_lammps);
}

} // namespace
} // namespace psm::verification
