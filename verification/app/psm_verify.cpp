// psm_verify: the harness. Runs the declared checks (verification/checks.yaml) on both solvers,
// judges them, keeps regression baselines (docs/harness.md).
//   psm_verify list [--label quick|full] [--select TEXT[,TEXT...]]
//   psm_verify run [--label L] [--select TEXT[,TEXT...]] [--set k=v]... [--ranks N]
//   psm_verify check ID                                       (one check; what CTest calls)
//   psm_verify baseline save NAME [--label L] [--select TEXT]
//   psm_verify baseline compare NAME [--solver S] [--set k=v]... [--ranks N]
//   psm_verify baseline update NAME        (compare, then store what the same runs give now)
//   psm_verify ctest-file FILE                                (CTest: one test per check)
//   psm_verify study FILE [--select ID,...] [--label report|full]   (one tidy CSV per study;
//                                  with `lines`: ID.lines.dat, ID.md, ID.title.txt as well;
//                                  `table`: ID.table.{csv,md}; `facts`: ID.facts.md;
//                                  `export`: ID.LINE.FILE)
// Options: --out DIR (checks.md, checks.csv; default results/verify), --runs DIR (the run store,
// default OUT/runs), --reuse (take finished runs of the store whose key matches), --jobs N (1 to
// 64 runs at a time, default 2), --checks FILE, --baselines DIR, --tolerances FILE,
// --without-fem (as if psm_fem were not built), --ranks N (1 to 64: every psm_fem run whose check
// states no `ranks:` runs on N MPI ranks, through mpirun when N > 1).
// Exit status: 0 all passed / no regression, 1 a check failed / a regression, 2 bad usage or
// input, 77 skipped (the check or baseline needs psm_fem, which is not built), 128 + signal when
// interrupted by SIGINT or SIGTERM (the runs in progress are ended and recorded).
#include "common/io/atomic_file.h"
#include "verification/src/baseline.h"
#include "verification/src/checks.h"
#include "verification/src/runner.h"
#include "verification/src/studies.h"
#include "verification/src/study_lines.h"
#include "verification/src/study_tables.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#ifndef PSM_SOURCE_DIR
#error "PSM_SOURCE_DIR must be defined"
#endif
#ifndef PSM_HAVE_FEM
#define PSM_HAVE_FEM 0
#endif
#ifndef PSM_MPIEXEC
#define PSM_MPIEXEC ""
#endif

namespace {

using namespace psm::verify;
namespace fs = std::filesystem;

constexpr int kExitSkipped = 77; // CTest: SKIP_RETURN_CODE

struct Args {
  std::vector<std::string> positional;
  std::string label, select, solver, out = "results/verify", runs;
  std::string checks = PSM_SOURCE_DIR "/verification/checks.yaml";
  std::string baselines = PSM_SOURCE_DIR "/verification/baselines";
  std::string tolerances = PSM_SOURCE_DIR "/verification/tolerances.yaml";
  int jobs = 2;
  int ranks = 0; ///< --ranks (0: not given)
  bool reuse = false;
  bool fem = PSM_HAVE_FEM;
  std::vector<std::pair<std::string, std::string>> set;
  bool available(const std::string& solver) const { return solver != "psm_fem" || fem; }
};

int jobs_of(const std::string& text) {
  const std::optional<double> v = parse_number(text);
  if (!v || *v != static_cast<double>(static_cast<int>(*v)) || *v < 1 || *v > 64)
    throw std::invalid_argument("--jobs " + text + ": must be a whole number from 1 to 64");
  return static_cast<int>(*v);
}

void require_file(const std::string& option, const std::string& path) {
  if (!fs::is_regular_file(path))
    throw std::invalid_argument(option + " " + path + ": " +
                                (fs::exists(path) ? "not a file" : "no such file"));
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(s + " needs a value");
      return argv[++i];
    };
    if (s == "--label") {
      a.label = value();
      if (a.label != "quick" && a.label != "full" && a.label != "report")
        throw std::invalid_argument("--label " + a.label +
                                    ": valid labels are quick, full (checks), report, full "
                                    "(studies)");
    } else if (s == "--select")
      a.select = value();
    else if (s == "--solver") {
      a.solver = value();
      if (std::find(kSolvers.begin(), kSolvers.end(), a.solver) == kSolvers.end())
        throw std::invalid_argument("--solver " + a.solver + ": valid solvers are psm, psm_fem");
    } else if (s == "--out")
      a.out = value();
    else if (s == "--runs")
      a.runs = value();
    else if (s == "--checks")
      a.checks = value();
    else if (s == "--baselines")
      a.baselines = value();
    else if (s == "--tolerances")
      a.tolerances = value();
    else if (s == "--jobs")
      a.jobs = jobs_of(value());
    else if (s == "--ranks") {
      const std::string v = value();
      try {
        a.ranks = parse_ranks(v);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("--ranks " + std::string(e.what()));
      }
      if (a.ranks > 1 && std::string(PSM_MPIEXEC).empty())
        throw std::invalid_argument("--ranks " + v + ": no MPI launcher (mpirun was not found "
                                    "when psm_verify was built; scripts/setup.sh installs it)");
    } else if (s == "--reuse")
      a.reuse = true;
    else if (s == "--without-fem")
      a.fem = false;
    else if (s == "--set") {
      const std::string kv = value();
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--set " + kv + ": needs key=value");
      a.set.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else if (s.rfind("--", 0) == 0)
      throw std::invalid_argument("unknown option " + s);
    else
      a.positional.push_back(s);
  }
  if (a.positional.empty()) throw std::invalid_argument("no command");
  if (a.runs.empty()) a.runs = a.out + "/runs";
  const std::string& cmd = a.positional[0];
  if (cmd != "baseline" && cmd != "study") require_file("--checks", a.checks);
  if (cmd == "study" && a.positional.size() == 2) require_file("study", a.positional[1]);
  if (cmd == "baseline") require_file("--tolerances", a.tolerances);
  return a;
}

RunnerOptions runner_options(const Args& a) {
  RunnerOptions o;
  o.bin_dir = PSM_BIN_DIR;
  o.fem_bin_dir = PSM_FEM_BIN_DIR;
  o.cases_dir = PSM_SOURCE_DIR "/cases";
  o.runs_dir = a.runs;
  o.jobs = a.jobs;
  o.reuse = a.reuse;
  o.extra_overrides = a.set;
  o.ranks = a.ranks;
  o.mpiexec = PSM_MPIEXEC;
  return o;
}

/// Ends the process the way the signal would have, after the runs were ended and recorded.
void exit_if_interrupted() {
  if (const int sig = interrupted()) {
    std::cerr << "psm_verify: interrupted by signal " << sig
              << "; the runs in progress were ended (outcome.yaml: status interrupted)\n";
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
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

std::string missing_solver(const Args& a, const std::vector<std::string>& solvers) {
  for (const std::string& s : solvers)
    if (!a.available(s)) return s;
  return "";
}

/// What a check needs that is not there: a solver not built, or mpirun for a run on ranks.
std::string missing_for(const Args& a, const Check& c) {
  if (std::string s = missing_solver(a, c.solvers()); !s.empty()) return s;
  if (std::string(PSM_MPIEXEC).empty())
    for (const std::vector<RunSpec>* list : {&c.runs, &c.references})
      for (const RunSpec& r : *list)
        if (r.ranks > 1) return "mpirun";
  return "";
}

/// Runs the checks' runs (and references), judges, prints a table; returns the numbers failed
/// and skipped.
std::pair<int, int> run_checks(const std::vector<Check>& checks, const Args& a) {
  std::vector<RunSpec> specs;
  std::vector<double> timeouts;
  for (const Check& c : checks) {
    if (!missing_for(a, c).empty()) continue;
    for (const RunSpec& r : c.runs)
      specs.push_back(r), timeouts.push_back(c.timeout_seconds);
    for (const RunSpec& r : c.references)
      specs.push_back(r), timeouts.push_back(c.timeout_seconds);
  }
  const std::vector<RunOutcome> outcomes = run_all(specs, timeouts, runner_options(a));
  exit_if_interrupted();
  size_t k = 0;
  int n_failed = 0, n_skipped = 0;
  std::ostringstream table, csv;
  table << "| check | label | requirement | measured (per run) | result |\n|---|---|---|---|---|\n";
  csv << "check,label,result,detail\n";
  for (const Check& c : checks) {
    std::string result, detail;
    if (const std::string s = missing_for(a, c); !s.empty()) {
      ++n_skipped;
      result = "skipped";
      detail = s == "mpirun" ? "mpirun was not found at build time (scripts/setup.sh): its runs "
                               "on MPI ranks not run, not judged"
                             : s + " is not built (PSM_BUILD_FEM=OFF): not run, not judged";
      std::cout << "SKIP " << c.id << ": " << detail << "\n";
    } else {
      std::vector<Summary> runs, refs;
      for (size_t i = 0; i < c.runs.size(); ++i)
        runs.push_back(outcomes[k++].summary);
      for (size_t i = 0; i < c.references.size(); ++i)
        refs.push_back(outcomes[k++].summary);
      const Verdict v = judge(c, runs, refs);
      n_failed += !v.passed;
      result = v.passed ? "pass" : "FAIL";
      std::cout << (v.passed ? "PASS " : "FAIL ") << c.id << ": " << c.requirement << "\n"
                << "     source: " << c.source << "\n";
      std::istringstream lines(v.detail);
      for (std::string line; std::getline(lines, line);)
        std::cout << "     " << line << "\n";
      detail = v.detail; // one line per run -> "; "-separated, no '|' or '"'
      while (!detail.empty() && detail.back() == '\n')
        detail.pop_back();
      for (char& ch : detail)
        if (ch == '\n')
          ch = ';';
        else if (ch == '|' || ch == '"')
          ch = ' ';
    }
    table << "| " << c.id << " | " << c.label << " | " << c.requirement << " | " << detail << " | "
          << result << " |\n";
    csv << c.id << "," << c.label << "," << result << ",\"" << detail << "\"\n";
  }
  fs::create_directories(a.out);
  psm::io::write_file_atomic(a.out + "/checks.md", table.str());
  psm::io::write_file_atomic(a.out + "/checks.csv", csv.str());
  std::cout << checks.size() - n_failed - n_skipped << " passed, " << n_failed << " failed, "
            << n_skipped << " skipped\n";
  return {n_failed, n_skipped};
}

int baseline_save(const Args& a, const std::string& dir) {
  if (!a.solver.empty())
    throw std::invalid_argument("baseline save takes every solver (no --solver)");
  if (a.ranks != 0)
    throw std::invalid_argument("baseline save stores the runs as the checks state them (no "
                                "--ranks; compare a baseline on N ranks with baseline compare "
                                "NAME --ranks N)");
  std::vector<RunSpec> specs;
  std::vector<double> timeouts;
  for (const Check& c : selected(a)) {
    if (c.expect.kind == Expectation::Kind::fails_with) continue; // meant to fail: no values
    if (const std::string s = missing_solver(a, c.solvers()); !s.empty())
      throw std::invalid_argument("check " + c.id + " needs " + s +
                                  ", which is not built: a baseline without it is incomplete");
    for (const RunSpec& r : c.runs)
      specs.push_back(r), timeouts.push_back(c.timeout_seconds);
  }
  const std::vector<RunOutcome> runs = run_all(specs, timeouts, runner_options(a));
  exit_if_interrupted();
  for (const RunOutcome& r : runs)
    if (r.summary.count("status") == 0 || r.summary.at("status") != "ok")
      throw std::runtime_error("run " + r.spec.id() + " did not succeed; no baseline saved");
  const Tolerances tol = load_tolerances(a.tolerances);
  fs::remove_all(dir);
  save_baseline(dir, runs, tol);
  std::cout << "saved " << runs.size() << " runs to " << dir << "\n";
  return 0;
}

/// compare, or (update) compare and then store what the runs give now: how an intended change
/// of the method is accepted (the printed table goes into the commit message).
int baseline_compare(const Args& a, const std::string& dir, bool update) {
  if (update && !a.set.empty()) throw std::invalid_argument("baseline update takes no --set");
  if (update && a.ranks != 0) throw std::invalid_argument("baseline update takes no --ranks");
  const Tolerances tol = load_tolerances(a.tolerances);
  std::vector<BaselineFile> files;
  int n_skipped = 0;
  for (BaselineFile& b : load_baseline(dir)) {
    if (!a.solver.empty() && b.spec.solver != a.solver) continue;
    if (!a.available(b.spec.solver)) {
      std::cout << "SKIP " << b.path << ": " << b.spec.solver << " is not built\n";
      ++n_skipped;
      continue;
    }
    files.push_back(std::move(b));
  }
  if (files.empty() && n_skipped == 0)
    throw std::invalid_argument(dir + ": no baseline file for solver " + a.solver);
  std::vector<RunSpec> specs;
  for (const BaselineFile& b : files)
    specs.push_back(b.spec);
  const std::vector<RunOutcome> runs =
      run_all(specs, std::vector<double>(specs.size(), 600.0), runner_options(a));
  exit_if_interrupted();
  const std::vector<Difference> d = compare_baseline(files, runs, tol);
  std::cout << format_differences(d, true);
  if (n_skipped > 0)
    std::cout << n_skipped << " baseline runs not compared (their solver is not built)\n";
  if (update) {
    if (n_skipped > 0 || !a.solver.empty())
      throw std::invalid_argument("baseline update rewrites every run of " + dir +
                                  ": it needs every solver (no --solver, psm_fem built)");
    for (const RunOutcome& r : runs)
      if (r.summary.count("status") == 0 || r.summary.at("status") != "ok")
        throw std::runtime_error("run " + r.spec.id() + " did not succeed; baseline not updated");
    for (const BaselineFile& b : files) {
      fs::remove(b.path);
      if (b.curve) fs::remove(*b.curve);
    }
    save_baseline(dir, runs, tol);
    std::cout << "updated " << runs.size() << " runs in " << dir << "\n";
    return 0;
  }
  for (const Difference& x : d)
    if (x.regression) return 1;
  return n_skipped > 0 ? kExitSkipped : 0;
}

std::string ctest_file(const Args& a) {
  std::ostringstream out;
  for (const Check& c : load_checks(a.checks)) {
    out << "add_test(check." << c.id << " \"" << PSM_VERIFY_EXE << "\" check " << c.id
        << " --checks \"" << a.checks << "\" --out \"" << a.out << "\" --runs \"" << a.runs
        << "\" --reuse)\n"
        << "set_tests_properties(check." << c.id << " PROPERTIES LABELS \"check;" << c.label
        << "\" SKIP_RETURN_CODE " << kExitSkipped << " FIXTURES_REQUIRED psm_runs TIMEOUT "
        << static_cast<int>(c.timeout_seconds * (c.runs.size() + c.references.size()) + 60)
        << ")\n";
  }
  return out.str();
}

/// Runs the selected studies of a studies file into OUT/<id>.csv; 1 if a run failed.
int run_studies(const Args& a) {
  if (a.positional.size() != 2) throw std::invalid_argument("study needs FILE");
  std::vector<Study> studies;
  for (Study& s : load_studies(a.positional[1]))
    if ((a.label.empty() || s.label == a.label) && matches(s.id, a.select))
      studies.push_back(std::move(s));
  if (studies.empty()) throw std::invalid_argument("no study matches the selection");
  std::vector<RunSpec> specs;
  std::vector<double> timeouts;
  for (const Study& s : studies)
    for (const RunSpec& r : s.runs) {
      if (!a.available(r.solver))
        throw std::invalid_argument("study " + s.id + " needs " + r.solver + ", which is not built");
      specs.push_back(r), timeouts.push_back(s.timeout_seconds);
    }
  const std::vector<RunOutcome> outcomes = run_all(specs, timeouts, runner_options(a));
  exit_if_interrupted();
  fs::create_directories(a.out);
  int n_failed = 0;
  size_t k = 0;
  for (const Study& s : studies) {
    const std::vector<RunOutcome> mine(outcomes.begin() + k, outcomes.begin() + k + s.runs.size());
    k += s.runs.size();
    for (const RunOutcome& r : mine)
      if (r.summary.count("status") == 0 || r.summary.at("status") != "ok") {
        ++n_failed;
        std::cerr << "study " << s.id << ": run " << r.effective.id() << " "
                  << (r.summary.count("status") ? r.summary.at("status") : "?") << ": "
                  << (r.summary.count("error") ? r.summary.at("error") : "") << "\n";
      }
    psm::io::write_file_atomic(a.out + "/" + s.id + ".csv", study_csv(s, mine));
    std::cout << a.out << "/" << s.id << ".csv: " << s.runs.size() << " runs\n";
    if (s.table) { // study_tables.h
      psm::io::write_file_atomic(a.out + "/" + s.id + ".table.csv", table_csv(s, mine));
      psm::io::write_file_atomic(a.out + "/" + s.id + ".table.md", table_markdown(s, mine));
    }
    if (!s.facts.empty())
      psm::io::write_file_atomic(a.out + "/" + s.id + ".facts.md", facts_markdown(s, mine));
    for (const auto& [from, to] : export_files(s, mine, a.out))
      fs::copy_file(from, to, fs::copy_options::overwrite_existing);
    if (s.lines) { // the figure's data and the prose's tables (study_lines.h)
      const std::vector<Line> lines = study_lines(s, mine);
      psm::io::write_file_atomic(a.out + "/" + s.id + ".lines.dat", lines_dat(lines));
      psm::io::write_file_atomic(a.out + "/" + s.id + ".md", lines_markdown(s, lines));
      psm::io::write_file_atomic(a.out + "/" + s.id + ".title.txt", s.title + "\n");
      std::cout << a.out << "/" << s.id << ".lines.dat, .md, .title.txt: " << lines.size()
                << " lines\n";
    }
  }
  return n_failed > 0 ? 1 : 0;
}

int main_impl(const Args& a) {
  const std::string& cmd = a.positional[0];
  if (cmd == "list") {
    for (const Check& c : selected(a))
      std::cout << c.id << "  [" << c.label << "]  " << c.requirement << "\n";
    return 0;
  }
  if (cmd == "run") return run_checks(selected(a), a).first ? 1 : 0;
  if (cmd == "check") {
    if (a.positional.size() != 2) throw std::invalid_argument("check needs one ID");
    for (Check& c : load_checks(a.checks))
      if (c.id == a.positional[1]) {
        Args one = a;
        one.out = a.out + "/" + c.id; // own report folder: checks run concurrently under ctest
        const auto [failed, skipped] = run_checks({c}, one);
        return failed ? 1 : skipped ? kExitSkipped : 0;
      }
    throw std::invalid_argument("no check '" + a.positional[1] + "' in " + a.checks);
  }
  if (cmd == "study") return run_studies(a);
  if (cmd == "ctest-file") {
    if (a.positional.size() != 2) throw std::invalid_argument("ctest-file needs FILE");
    psm::io::write_file_atomic(a.positional[1], ctest_file(a));
    return 0;
  }
  if (cmd == "baseline") {
    if (a.positional.size() != 3) throw std::invalid_argument("baseline save|compare|update NAME");
    const std::string dir = a.baselines + "/" + a.positional[2];
    if (a.positional[1] == "save") return baseline_save(a, dir);
    if (a.positional[1] == "compare") return baseline_compare(a, dir, false);
    if (a.positional[1] == "update") return baseline_compare(a, dir, true);
    throw std::invalid_argument("baseline " + a.positional[1] +
                                ": valid are save, compare, update");
  }
  throw std::invalid_argument("unknown command '" + cmd + "'");
}

} // namespace

int main(int argc, char** argv) {
  install_interrupt_handlers();
  try {
    return main_impl(parse(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::cerr << "psm_verify: " << e.what() << "\n(see the comment at the top of psm_verify.cpp or "
              << "docs/harness.md)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "psm_verify: " << e.what() << "\n";
    return 2;
  }
}
