// psm_verify: the harness. Runs the declared checks (verification/checks.yaml) on both solvers,
// judges them, keeps regression baselines.
//   psm_verify list [--label quick|full]
//   psm_verify run [--label L] [--select TEXT[,TEXT...]] [--jobs N] [--out DIR] [--set k=v]... [--reuse]
//   psm_verify check ID [--out DIR]                           (one check; what CTest calls)
//   psm_verify baseline save NAME [--label L] [--select TEXT] [--out DIR]
//   psm_verify baseline compare NAME [--out DIR] [--set k=v]... [--reuse]
//   psm_verify ctest-file FILE                                (CTest: one test per check)
// --checks FILE (default verification/checks.yaml), --baselines DIR (verification/baselines).
// Exit status: 0 all passed / no regression, 1 a check failed / a regression, 2 bad usage/input.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "common/io/atomic_file.h"
#include "verification/src/baseline.h"
#include "verification/src/checks.h"
#include "verification/src/runner.h"

#ifndef PSM_SOURCE_DIR
#error "PSM_SOURCE_DIR must be defined"
#endif

namespace {

using namespace psm::verify;
namespace fs = std::filesystem;

struct Args {
  std::vector<std::string> positional;
  std::string label, select, out = "results/verify", checks = PSM_SOURCE_DIR "/verification/checks.yaml";
  std::string baselines = PSM_SOURCE_DIR "/verification/baselines";
  std::string tolerances = PSM_SOURCE_DIR "/verification/tolerances.yaml";
  int jobs = 2;
  bool reuse = false;
  std::vector<std::pair<std::string, std::string>> set;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(s + " needs a value");
      return argv[++i];
    };
    if (s == "--label") a.label = value();
    else if (s == "--select") a.select = value();
    else if (s == "--out") a.out = value();
    else if (s == "--checks") a.checks = value();
    else if (s == "--baselines") a.baselines = value();
    else if (s == "--jobs") a.jobs = std::stoi(value());
    else if (s == "--reuse") a.reuse = true;
    else if (s == "--set") {
      const std::string kv = value();
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set needs key=value");
      a.set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (s.rfind("--", 0) == 0) throw std::invalid_argument("unknown option " + s);
    else a.positional.push_back(s);
  }
  if (a.positional.empty()) throw std::invalid_argument("no command");
  return a;
}

RunnerOptions runner_options(const Args& a, const std::string& out) {
  RunnerOptions o;
  o.bin_dir = PSM_BIN_DIR;
  o.fem_bin_dir = PSM_FEM_BIN_DIR;
  o.cases_dir = PSM_SOURCE_DIR "/cases";
  o.out_dir = out;
  o.jobs = a.jobs;
  o.reuse = a.reuse;
  o.extra_overrides = a.set;
  return o;
}

/// --select TEXT[,TEXT...]: the checks whose id contains any of the texts.
bool matches(const std::string& id, const std::string& select) {
  if (select.empty()) return true;
  std::istringstream parts(select);
  for (std::string part; std::getline(parts, part, ',');)
    if (!part.empty() && id.find(part) != std::string::npos) return true;
  return false;
}

std::vector<Check> selected(const Args& a) {
  std::vector<Check> all = load_checks(a.checks), out;
  for (Check& c : all)
    if ((a.label.empty() || c.label == a.label) && matches(c.id, a.select))
      out.push_back(std::move(c));
  if (out.empty()) throw std::invalid_argument("no check matches the selection");
  return out;
}

/// Runs the checks' runs (and references), judges, prints a table; returns the number failed.
int run_checks(const std::vector<Check>& checks, const Args& a) {
  std::vector<RunSpec> specs;
  std::vector<double> timeouts;
  for (const Check& c : checks) {
    for (const RunSpec& r : c.runs) specs.push_back(r), timeouts.push_back(c.timeout_seconds);
    for (const RunSpec& r : c.references) specs.push_back(r), timeouts.push_back(c.timeout_seconds);
  }
  const std::vector<RunOutcome> outcomes = run_all(specs, timeouts, runner_options(a, a.out));
  size_t k = 0;
  int n_failed = 0;
  std::ostringstream table, csv;
  table << "| check | label | requirement | measured (per run) | result |\n|---|---|---|---|---|\n";
  csv << "check,label,result,detail\n";
  for (const Check& c : checks) {
    std::vector<Summary> runs, refs;
    for (size_t i = 0; i < c.runs.size(); ++i) runs.push_back(outcomes[k++].summary);
    for (size_t i = 0; i < c.references.size(); ++i) refs.push_back(outcomes[k++].summary);
    const Verdict v = judge(c, runs, refs);
    n_failed += !v.passed;
    std::cout << (v.passed ? "PASS " : "FAIL ") << c.id << ": " << c.requirement << "\n"
              << "     source: " << c.source << "\n";
    std::istringstream lines(v.detail);
    for (std::string line; std::getline(lines, line);) std::cout << "     " << line << "\n";
    std::string detail = v.detail;  // one line per run -> "; "-separated, no '|' or '"'
    while (!detail.empty() && detail.back() == '\n') detail.pop_back();
    for (char& ch : detail)
      if (ch == '\n') ch = ';';
      else if (ch == '|' || ch == '"') ch = ' ';
    table << "| " << c.id << " | " << c.label << " | " << c.requirement << " | " << detail << " | "
          << (v.passed ? "pass" : "FAIL") << " |\n";
    csv << c.id << "," << c.label << "," << (v.passed ? "pass" : "fail") << ",\"" << detail << "\"\n";
  }
  fs::create_directories(a.out);
  psm::io::write_file_atomic(a.out + "/checks.md", table.str());
  psm::io::write_file_atomic(a.out + "/checks.csv", csv.str());
  std::cout << checks.size() - n_failed << " passed, " << n_failed << " failed\n";
  return n_failed;
}

int main_impl(const Args& a) {
  const std::string& cmd = a.positional[0];
  if (cmd == "list") {
    for (const Check& c : selected(a)) std::cout << c.id << "  [" << c.label << "]  " << c.requirement << "\n";
    return 0;
  }
  if (cmd == "run") return run_checks(selected(a), a) ? 1 : 0;
  if (cmd == "check") {
    if (a.positional.size() != 2) throw std::invalid_argument("check needs one ID");
    for (Check& c : load_checks(a.checks))
      if (c.id == a.positional[1]) {
        Args one = a;
        one.out = a.out + "/" + c.id;  // own folder: checks may run concurrently under ctest -j
        return run_checks({c}, one) ? 1 : 0;
      }
    throw std::invalid_argument("no check '" + a.positional[1] + "'");
  }
  if (cmd == "ctest-file") {
    if (a.positional.size() != 2) throw std::invalid_argument("ctest-file needs FILE");
    std::ostringstream out;
    for (const Check& c : load_checks(a.checks)) {
      out << "add_test(check." << c.id << " \"" << PSM_VERIFY_EXE << "\" check " << c.id
          << " --checks \"" << a.checks << "\" --out \"" << a.out << "\")\n"
          << "set_tests_properties(check." << c.id << " PROPERTIES LABELS \"check;" << c.label
          << "\" TIMEOUT "
          << static_cast<int>(c.timeout_seconds * (c.runs.size() + c.references.size()) + 60)
          << ")\n";
    }
    psm::io::write_file_atomic(a.positional[1], out.str());
    return 0;
  }
  if (cmd == "baseline") {
    if (a.positional.size() != 3) throw std::invalid_argument("baseline save|compare NAME");
    const std::string dir = a.baselines + "/" + a.positional[2];
    if (a.positional[1] == "save") {
      std::vector<RunSpec> specs;
      std::vector<double> timeouts;
      for (const Check& c : selected(a)) {
        if (c.expect.kind == Expectation::Kind::fails_with) continue;  // meant to fail: no values
        for (const RunSpec& r : c.runs) specs.push_back(r), timeouts.push_back(c.timeout_seconds);
      }
      const std::vector<RunOutcome> runs = run_all(specs, timeouts, runner_options(a, a.out));
      for (const RunOutcome& r : runs)
        if (r.summary.count("status") == 0 || r.summary.at("status") != "ok")
          throw std::runtime_error("run " + r.spec.id() + " did not succeed; no baseline saved");
      fs::remove_all(dir);
      save_baseline(dir, runs, load_tolerances(a.tolerances));
      std::cout << "saved " << runs.size() << " runs to " << dir << "\n";
      return 0;
    }
    if (a.positional[1] == "compare") {
      const std::vector<RunSpec> specs = baseline_runs(dir);
      const std::vector<RunOutcome> runs =
          run_all(specs, std::vector<double>(specs.size(), 600.0), runner_options(a, a.out));
      const std::vector<Difference> d = compare_baseline(
          dir, runs, load_tolerances(a.tolerances));
      std::cout << format_differences(d, true);
      for (const Difference& x : d)
        if (x.regression) return 1;
      return 0;
    }
  }
  throw std::invalid_argument("unknown command '" + cmd + "'");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return main_impl(parse(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "psm_verify: " << e.what() << "\n(see the comment at the top of psm_verify.cpp or "
              << "verification/README.md)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "psm_verify: " << e.what() << "\n";
    return 2;
  }
}
