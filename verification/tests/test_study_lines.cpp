// Cost against error from a study (study_lines.h): medians over repetitions, errors relative to
// a reference line, the cost to reach a target interpolated on the log-log line (hand-computed
// values), and the loader's refusals of a malformed `lines`.
#include "verification/src/study_lines.h"
#include "verification/tests/study_test_files.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace psm::verification {
namespace {

namespace fs = std::filesystem;

const std::string kFile = "psm_verify_test_study_lines.yaml";
std::string write_temp(const std::string& text) {
  return testing::write_temp(text, kFile);
}
std::string load_error(const std::string& text) {
  return testing::load_error(text, kFile);
}

const char* kLines = R"(studies:
  - id: speed
    title: cost against error
    repeat: 3
    runs:
      - case: manufactured-square
        line: cheap
        for_each: {particles.spacing: ["0.1", "0.05"]}
      - case: manufactured-square
        solver: psm_fem
        line: accurate
        set: {fem.degree: 2}
        for_each: {particles.spacing: ["0.1", "0.05"]}
    columns: [energy_error_relative, solve_seconds]
    lines:
      x: solve_seconds
      y: energy_error_relative
      along: particles.spacing
      along_label: h [mm]
      along_scale: 1000
      targets: [5.0e-2, 0.2, 1.0e-3]
      cost_to_match: [[cheap, accurate]]
)";

/// A line of two points: h = 0.1 (cost 1, error 0.1) and h = 0.05 (cost 4, error 0.025).
Line two_points() {
  Line l{"cheap", {}, {}};
  l.points.push_back({"0.1", 0.1, 1, 1.0, 1.0, 1.0, 0.1});
  l.points.push_back({"0.05", 0.05, 1, 4.0, 4.0, 4.0, 0.025});
  return l;
}

// shall interpolate the cost to reach an error on the log-log line between the bracketing runs
// (hand-computed: 0.05 is half-way in log between 0.1 and 0.025, so the cost is sqrt(1 * 4) = 2
// and h = 0.1 / sqrt(2)), give the coarsest run's cost as a bound when it is already below, and
// "not reached" past the finest run unless extrapolation is asked (h on the finest step's order
// 2: 0.01 at 1e-3; the cost 4 (0.05 / 0.01)^2 = 100)
TEST(StudyLines, CostToReachInterpolatesOnTheLogLogLine) {
  const Line l = two_points();
  Reach r = cost_to_reach(l, 0.05);
  EXPECT_EQ(r.kind, Reach::Kind::reached);
  EXPECT_NEAR(r.x, 2.0, 1e-12);
  EXPECT_NEAR(r.along_value, 0.1 / std::sqrt(2.0), 1e-12);
  r = cost_to_reach(l, 0.2);
  EXPECT_EQ(r.kind, Reach::Kind::at_coarsest);
  EXPECT_EQ(r.x, 1.0);
  EXPECT_EQ(cost_to_reach(l, 1e-3).kind, Reach::Kind::not_reached);
  r = cost_to_reach(l, 1e-3, true);
  EXPECT_EQ(r.kind, Reach::Kind::extrapolated);
  EXPECT_NEAR(r.along_value, 0.01, 1e-12); // error ~ h^2: h = 0.1 sqrt(1e-3 / 0.1)
  EXPECT_NEAR(r.x, 4.0 * 25.0, 1e-9);      // the finest cost times (0.05 / 0.01)^2
  EXPECT_EQ(cost_to_reach(l, 0.025).kind, Reach::Kind::reached); // exactly the finest point
  EXPECT_NEAR(cost_to_reach(l, 0.025).x, 4.0, 1e-12);
}

// shall not extrapolate a floor: where the finest step does not lower the error, the error
// below it is not reached at any cost
TEST(StudyLines, AFloorIsNeverExtrapolated) {
  Line l = two_points();
  l.points[1].y = 0.1;
  EXPECT_EQ(cost_to_reach(l, 1e-3, true).kind, Reach::Kind::not_reached);
  l.points[1].y = 0.12; // rising
  EXPECT_EQ(cost_to_reach(l, 1e-3, true).kind, Reach::Kind::not_reached);
}

std::vector<RunOutcome> outcomes_for(const Study& s) {
  std::vector<RunOutcome> out(s.runs.size());
  for (size_t i = 0; i < s.runs.size(); ++i) {
    const bool fem = s.runs[i].solver == "psm_fem";
    const bool coarse = s.runs[i].overrides.back().second == "0.1";
    const double cost = (fem ? 10.0 : 1.0) * (coarse ? 1.0 : 4.0) * (1.0 + s.runs[i].repetition);
    const double error = fem ? (coarse ? 1e-3 : 2.5e-4) : (coarse ? 0.1 : 0.025);
    out[i].summary = {{"status", "ok"},
                      {"solve_seconds", std::to_string(cost)},
                      {"energy_error_relative", std::to_string(error)}};
  }
  return out;
}

// shall take the median cost over the repetitions with its range, order a line's points from
// the coarsest h, and leave out (and name) a failed run
TEST(StudyLines, PointsAreMediansOverRepetitionsWithTheirRange) {
  const Study s = load_studies(write_temp(kLines))[0];
  ASSERT_EQ(s.runs.size(), 12u); // 2 blocks x 2 spacings x 3 repetitions
  EXPECT_EQ(s.runs[2].repetition, 1);
  EXPECT_NE(s.runs[2].id(), s.runs[0].id());
  std::vector<RunOutcome> out = outcomes_for(s);
  const std::vector<Line> lines = study_lines(s, out);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].name, "cheap");
  ASSERT_EQ(lines[0].points.size(), 2u);
  EXPECT_EQ(lines[0].points[0].along, "0.1");
  EXPECT_EQ(lines[0].points[0].n, 3);
  EXPECT_DOUBLE_EQ(lines[0].points[0].x, 2.0); // costs 1, 2, 3
  EXPECT_DOUBLE_EQ(lines[0].points[0].x_min, 1.0);
  EXPECT_DOUBLE_EQ(lines[0].points[0].x_max, 3.0);
  EXPECT_DOUBLE_EQ(lines[1].points[1].x, 80.0); // 40, 80, 120
  out[1].summary["status"] = "timeout";         // cheap, h = 0.05, repetition 0
  const std::vector<Line> with_failure = study_lines(s, out);
  EXPECT_EQ(with_failure[0].points[1].n, 2);
  EXPECT_DOUBLE_EQ(with_failure[0].points[1].x, 10.0); // median of 8 and 12
  ASSERT_EQ(with_failure[0].missing.size(), 1u);
  EXPECT_NE(with_failure[0].missing[0].find("0.05: timeout"), std::string::npos);
  const std::string md = lines_markdown(s, lines);
  EXPECT_NE(md.find("| cheap | 1.00e-01: 2 [1, 3] | 2.50e-02: 8 [4, 12] |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("≤ 2 (the coarsest run, h [mm] = 100)"), std::string::npos) << md;
  EXPECT_NE(md.find("not reached"), std::string::npos) << md;
  EXPECT_NE(md.find("extrapolated on the order of its finest step"), std::string::npos) << md;
  const std::string dat = lines_dat(lines);
  EXPECT_EQ(dat.find("\"cheap\" x x_min x_max y along\n2 1 3 0.1 0.1\n"), 0u) << dat;
  EXPECT_NE(dat.find("\n\n\n\"accurate\""), std::string::npos) << dat;
}

// shall measure a line's error relative to a reference line at the same h
TEST(StudyLines, ErrorsRelativeToAReferenceLine) {
  std::string text = kLines;
  text.replace(text.find("      targets"), 0, "      relative_to: accurate\n");
  const Study s = load_studies(write_temp(text))[0];
  std::vector<RunOutcome> out = outcomes_for(s);
  const std::vector<Line> lines = study_lines(s, out);
  EXPECT_NEAR(lines[0].points[0].y, std::abs(0.1 / 1e-3 - 1.0), 1e-9);
  EXPECT_EQ(lines[1].points[0].y, 0.0);
}

// shall refuse a malformed `lines` or `repeat`, naming the file, the study and the key
TEST(StudyLines, MalformedLinesNameTheKey) {
  std::string bad = kLines;
  bad.replace(bad.find("y: energy_error_relative"), 24, "y: l2_error");
  std::string e = load_error(bad);
  EXPECT_NE(e.find("psm_verify_test_study_lines.yaml: study 'speed': lines.y: 'l2_error' is not "
                   "one of the study's columns"),
            std::string::npos)
      << e;
  bad = kLines;
  bad.replace(bad.find("[[cheap, accurate]]"), 19, "[[cheap, p3]]");
  e = load_error(bad);
  EXPECT_NE(e.find("lines.cost_to_match: 'p3' is not the line of any run block"), std::string::npos)
      << e;
  bad = kLines;
  bad.replace(bad.find("repeat: 3"), 9, "repeat: 0");
  e = load_error(bad);
  EXPECT_NE(e.find("repeat: '0' (valid: a whole number from 1 to 20)"), std::string::npos) << e;
  bad = kLines;
  bad.replace(bad.find("        line: cheap\n"), 20, "");
  e = load_error(bad);
  EXPECT_NE(e.find("runs.0.line: missing (the study has lines)"), std::string::npos) << e;
  bad = kLines;
  bad.replace(bad.find("along: particles.spacing"), 24, "along: particles.seed");
  e = load_error(bad);
  EXPECT_NE(e.find("lines.along: 'particles.seed' is set by none of the runs"), std::string::npos)
      << e;
  bad = kLines;
  bad.replace(bad.find("targets: [5.0e-2"), 16, "targets: [-1");
  e = load_error(bad);
  EXPECT_NE(e.find("lines.targets: must be errors > 0"), std::string::npos) << e;
  bad = kLines;
  bad.replace(bad.find("      along_scale"), 0, "      colour: red\n");
  e = load_error(bad);
  EXPECT_NE(e.find("lines.colour: unknown key"), std::string::npos) << e;
}

// `psm_verify study` on a studies file with an unknown key shall exit 2 naming the file, the
// study and the key, and run nothing
TEST(StudyLines, TheCommandRefusesAMalformedStudiesFileWithExit2) {
  const std::string file = write_temp(std::string(kLines) + "    colour: red\n");
  const std::string log = (fs::temp_directory_path() / "psm_verify_study_lines.log").string();
  const fs::path out = fs::temp_directory_path() / "psm_verify_study_lines_out";
  fs::remove_all(out);
  const int status = std::system((std::string(PSM_VERIFY_EXE) + " study " + file + " --out " +
                                  out.string() + " > " + log + " 2>&1")
                                     .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(file + ": study 'speed': colour: unknown key"), std::string::npos)
      << text.str();
  EXPECT_FALSE(fs::exists(out / "runs"));
}

} // namespace
} // namespace psm::verification
