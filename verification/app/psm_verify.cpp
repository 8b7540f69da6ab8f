// psm_verify: the harness. Runs the declared checks (verification/checks.yaml) on the solvers of
// the registry (verification/solvers.yaml), judges them, keeps regression baselines
// (docs/harness.md, docs/solver-contract.md).
//   psm_verify list [--label quick|full] [--select TEXT[,TEXT...]]
//   psm_verify keys [--select TEXT[,TEXT...]]   (the summary keys each check needs, a table)
//   psm_verify run [--label L] [--select TEXT[,TEXT...]] [--set k=v]... [--ranks N]
//   psm_verify check ID                                       (one check; what CTest calls)
//   psm_verify baseline save NAME [--label L] [--select TEXT]
//   psm_verify baseline compare NAME [--solver S] [--set k=v]... [--ranks N]
//   psm_verify baseline update NAME        (compare, then store what the same runs give now)
//   psm_verify ctest-file FILE                                (CTest: one test per check)
//   psm_verify study FILE [--select ID,...] [--label report|full]   (one tidy CSV per study;
//                                  with `lines`: ID.lines.dat, ID.md as well;
//                                  `table`: ID.table.{csv,md} (named: ID.NAME.table.*);
//                                  `facts`: ID.facts.{md,csv}; `export`: ID.LINE.FILE;
//                                  `curves`: ID.curves.dat; always ID.failed.md, ID.title.txt)
// Options: --out DIR (checks.md, checks.csv; default results/verify), --runs DIR (the run store,
// default OUT/runs), --reuse (take finished runs of the store whose key matches), --jobs N (1 to
// 64 runs at a time, default 2), --checks FILE, --baselines DIR, --tolerances FILE, --solvers FILE
// (the registry), --schema FILE (the summary's JSON Schema, default docs/summary.schema.json),
// --without-fem (as if psm_fem were not built), --ranks N (1 to 64: every run of an `mpi: true`
// solver whose check states no `ranks:` runs on N MPI ranks, through mpirun when N > 1).
// Exit status: 0 all passed / no regression, 1 a check failed / a regression, 2 bad usage or
// input, 77 skipped (the check or baseline needs a solver that is not available: psm_fem not
// built, a program of its `requires:` not found) or not applicable (a solver of the check lacks a
// feature of its case), 128 + signal when interrupted by SIGINT or SIGTERM (the runs in progress
// are ended and recorded).
#include "common/io/atomic_file.h"
#include "verification/src/baseline.h"
#include "verification/src/checks.h"
#include "verification/src/runner.h"
#include "verification/src/solvers.h"
#include "verification/src/studies.h"
#include "verification/src/study_derived.h"
#include "verification/src/study_facts.h"
#include "verification/src/study_lines.h"
#include "verification/src/study_tables.h"
#include "verification/src/summary_schema.h"

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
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

using namespace psm::verification;
namespace fs = std::filesystem;

constexpr int kExitSkipped = 77; // CTest: SKIP_RETURN_CODE

struct Args {
  std::vector<std::string> positional;
  std::string label, select, solver, out = "results/verify", runs;
  std::string checks = PSM_SOURCE_DIR "/verification/checks.yaml";
  std::string baselines = PSM_SOURCE_DIR "/verification/baselines";
  std::string tolerances = PSM_SOURCE_DIR "/verification/tolerances.yaml";
  std::string solvers = PSM_SOURCE_DIR "/verification/solvers.yaml";
  std::string schema = PSM_SOURCE_DIR "/docs/summary.schema.json";
  int jobs = 2;
  int ranks = 0; ///< --ranks (0: not given)
  bool reuse = false;
  bool fem = PSM_HAVE_FEM;
  std::vector<std::pair<std::string, std::string>> set;
  /// "" when the solver can run here; else why not (not built, a required program missing).
  std::string unavailable(const std::string& solver) const {
    if (solver == "psm_fem" && !fem) return "psm_fem is not built (PSM_BUILD_FEM=OFF)";
    const std::string why = unavailable_reason(solver_registry().at(solver), PSM_BUILD_DIR);
    return why.empty() ? "" : solver + " is not available: " + why;
  }
  bool available(const std::string& solver) const { return unavailable(solver).empty(); }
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
    else if (s == "--solver")
      a.solver = value();
    else if (s == "--solvers")
      a.solvers = value();
    else if (s == "--schema")
      a.schema = value();
    else if (s == "--out")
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
        throw std::invalid_argument("--ranks " + v +
                                    ": no MPI launcher (mpirun was not found "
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
  require_file("--solvers", a.solvers);
  require_file("--schema", a.schema);
  use_solver_registry(a.solvers); // before any checks, studies or baselines are read
  if (!a.solver.empty()) {
    try {
      solver_registry().at(a.solver);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("--solver " + std::string(e.what()));
    }
  }
  const std::string& cmd = a.positional[0];
  if (cmd != "baseline" && cmd != "study") require_file("--checks", a.checks);
  if (cmd == "study" && a.positional.size() == 2) require_file("study", a.positional[1]);
  if (cmd == "baseline") require_file("--tolerances", a.tolerances);
  return a;
}

RunnerOptions runner_options(const Args& a) {
  RunnerOptions o;
  o.build_dir = PSM_BUILD_DIR;
  o.schema = load_summary_schema(a.schema);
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

/// Why a solver of `solvers` cannot run here ("" : all can).
std::string missing_solver(const Args& a, const std::vector<std::string>& solvers) {
  for (const std::string& s : solvers)
    if (std::string why = a.unavailable(s); !why.empty()) return why;
  return "";
}

/// What a check needs that is not there: a solver not available, or mpirun for a run on ranks.
std::string missing_for(const Args& a, const Check& c) {
  if (std::string s = missing_solver(a, c.solvers()); !s.empty())
    return s + ": not run, not judged";
  if (std::string(PSM_MPIEXEC).empty())
    for (const std::vector<RunSpec>* list : {&c.runs, &c.references})
      for (const RunSpec& r : *list)
        if (r.ranks > 1)
          return "mpirun was not found at build time (scripts/setup.sh): its runs on MPI ranks "
                 "not run, not judged";
  return "";
}

/// A run whose solver lacks a feature its case asks for (solvers.yaml `features`): why ("" none).
/// A case that does not load is left to the run, which fails with the loader's message.
std::string not_applicable(const Args& a, const Check& c) {
  static std::map<std::string, std::vector<std::string>> cache; // case + overrides -> features
  for (const std::vector<RunSpec>* list : {&c.runs, &c.references})
    for (const RunSpec& r : *list) {
      std::vector<std::pair<std::string, std::string>> set = r.overrides;
      set.insert(set.end(), a.set.begin(), a.set.end());
      std::string key = r.case_name;
      for (const auto& [k, v] : set)
        key += "\n" + k + "=" + v;
      if (!cache.count(key)) {
        try {
          cache[key] = case_features(PSM_SOURCE_DIR "/cases/" + r.case_name + ".yaml", set);
        } catch (const std::exception&) {
          cache[key] = {};
        }
      }
      const std::string lacks = missing_features(solver_registry().at(r.solver), cache[key]);
      if (!lacks.empty())
        return "not applicable: " + r.solver + " does not support " + lacks + " (run " + r.id() +
               "; " + solver_registry().file + ")";
    }
  return "";
}

/// psm_verify keys: per check, the solvers and the summary keys its judgement reads (status
/// always; the quantity of its runs; the reference quantity of its references; error for
/// fails_with), and whether docs/summary.schema.json declares each (else: the solver's own key).
std::string keys_table(const std::vector<Check>& checks, const SummarySchema& schema) {
  std::ostringstream out;
  out << "| check | solver | key | declared in " << fs::path(schema.file).filename().string()
      << " |\n|---|---|---|---|\n";
  const auto row = [&](const Check& c, const std::string& solver, const std::string& key) {
    const bool declared = schema.properties.count(key) > 0;
    const bool required =
        std::find(schema.required.begin(), schema.required.end(), key) != schema.required.end();
    out << "| " << c.id << " | " << solver << " | " << key << " | "
        << (required   ? "required"
            : declared ? "optional"
                       : "no: the solver's own")
        << " |\n";
  };
  for (const Check& c : checks) {
    std::vector<std::string> run_solvers, ref_solvers;
    for (const RunSpec& r : c.runs)
      if (std::find(run_solvers.begin(), run_solvers.end(), r.solver) == run_solvers.end())
        run_solvers.push_back(r.solver);
    for (const RunSpec& r : c.references)
      if (std::find(ref_solvers.begin(), ref_solvers.end(), r.solver) == ref_solvers.end())
        ref_solvers.push_back(r.solver);
    for (const std::string& s : run_solvers) {
      row(c, s, "status");
      row(c, s, c.expect.kind == Expectation::Kind::fails_with ? "error" : c.quantity);
    }
    for (const std::string& s : ref_solvers) {
      row(c, s + " (reference)", "status");
      row(c, s + " (reference)", c.expect.reference_quantity);
    }
  }
  return out.str();
}

/// The detail of a check for checks.md: each run id `solver__case__overrides` of its runs and
/// references written `solver overrides` (the case is the check's; checks.csv keeps the ids).
std::string compact_run_names(std::string detail, const Check& c) {
  std::vector<RunSpec> all = c.runs;
  all.insert(all.end(), c.references.begin(), c.references.end());
  for (const RunSpec& r : all) {
    const std::string id = r.id(), head = r.solver + "__" + r.case_name;
    if (id.rfind(head, 0) != 0) continue;
    const std::string rest = id.substr(head.size());
    const std::string name = r.solver + (rest.size() > 2 ? " " + rest.substr(2) : "");
    for (std::size_t at = detail.find(id); at != std::string::npos;
         at = detail.find(id, at + name.size())) {
      const std::size_t end = at + id.size();
      if (end < detail.size() && detail[end] != ':' && detail[end] != ' ') continue; // a longer id
      detail.replace(at, id.size(), name);
    }
  }
  return detail;
}

/// Runs the checks' runs (and references), judges, prints a table; returns the numbers failed
/// and skipped. OUT/checks.md (run names compacted), OUT/checks.csv, and OUT/checks.tally.md:
/// "**P of N passed**" with the failed, skipped and not applicable counts.
std::pair<int, int> run_checks(const std::vector<Check>& checks, const Args& a) {
  std::vector<RunSpec> specs;
  std::vector<double> timeouts;
  std::vector<std::string> skip_reason, na_reason;
  for (const Check& c : checks) {
    skip_reason.push_back(missing_for(a, c));
    na_reason.push_back(skip_reason.back().empty() ? not_applicable(a, c) : "");
    if (!skip_reason.back().empty() || !na_reason.back().empty()) continue;
    for (const RunSpec& r : c.runs)
      specs.push_back(r), timeouts.push_back(c.timeout_seconds);
    for (const RunSpec& r : c.references)
      specs.push_back(r), timeouts.push_back(c.timeout_seconds);
  }
  const std::vector<RunOutcome> outcomes = run_all(specs, timeouts, runner_options(a));
  exit_if_interrupted();
  size_t k = 0;
  int n_failed = 0, n_skipped = 0, n_na = 0;
  std::ostringstream table, csv;
  table << "| check | label | requirement | measured (per run) | result |\n|---|---|---|---|---|\n";
  csv << "check,label,result,detail\n";
  for (size_t ci = 0; ci < checks.size(); ++ci) {
    const Check& c = checks[ci];
    std::string result, detail;
    if (!skip_reason[ci].empty()) {
      ++n_skipped;
      result = "skipped";
      detail = skip_reason[ci];
      std::cout << "SKIP " << c.id << ": " << detail << "\n";
    } else if (!na_reason[ci].empty()) {
      ++n_na;
      result = "n/a";
      detail = na_reason[ci];
      std::cout << "N/A  " << c.id << ": " << detail << "\n";
    } else {
      std::vector<RunSummary> runs, refs;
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
    table << "| " << c.id << " | " << c.label << " | " << c.requirement << " | "
          << compact_run_names(detail, c) << " | " << result << " |\n";
    csv << c.id << "," << c.label << "," << result << ",\"" << detail << "\"\n";
  }
  fs::create_directories(a.out);
  psm::io::write_file_atomic(a.out + "/checks.md", table.str());
  psm::io::write_file_atomic(a.out + "/checks.csv", csv.str());
  const std::size_t n_passed = checks.size() - n_failed - n_skipped - n_na;
  std::ostringstream tally;
  tally << "**" << n_passed << " of " << checks.size() << " passed**";
  if (n_failed + n_skipped + n_na > 0)
    tally << " (" << n_failed << " failed, " << n_skipped << " skipped, " << n_na
          << " not applicable)";
  psm::io::write_file_atomic(a.out + "/checks.tally.md", tally.str() + "\n");
  std::cout << n_passed << " passed, " << n_failed << " failed, " << n_skipped << " skipped, "
            << n_na << " not applicable\n";
  return {n_failed, n_skipped + n_na};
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
      throw std::invalid_argument("check " + c.id + ": " + s +
                                  ": a baseline without it is incomplete");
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
    if (const std::string why = a.unavailable(b.spec.solver); !why.empty()) {
      std::cout << "SKIP " << b.path << ": " << why << "\n";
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
    std::cout << n_skipped << " baseline runs not compared (their solver is not available)\n";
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
    std::string labels = "check;" + c.label;
    for (const std::string& s : c.solvers()) // a solver's own label (lammps): ctest -L lammps
      if (const std::string& l = solver_registry().at(s).label;
          !l.empty() && labels.find(";" + l) == std::string::npos)
        labels += ";" + l;
    out << "add_test(check." << c.id << " \"" << PSM_VERIFY_EXE << "\" check " << c.id
        << " --checks \"" << a.checks << "\" --out \"" << a.out << "\" --runs \"" << a.runs
        << "\" --reuse)\n"
        << "set_tests_properties(check." << c.id << " PROPERTIES LABELS \"" << labels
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
      if (const std::string why = a.unavailable(r.solver); !why.empty())
        throw std::invalid_argument("study " + s.id + ": " + why);
      specs.push_back(r), timeouts.push_back(s.timeout_seconds);
    }
  const std::vector<RunOutcome> outcomes = run_all(specs, timeouts, runner_options(a));
  exit_if_interrupted();
  fs::create_directories(a.out);
  int n_failed = 0;
  size_t k = 0;
  for (const Study& s : studies) {
    std::vector<RunOutcome> mine(outcomes.begin() + k, outcomes.begin() + k + s.runs.size());
    k += s.runs.size();
    apply_derived(s, mine); // study_derived.h
    std::string failed;
    for (const RunOutcome& r : mine)
      if (r.summary.count("status") == 0 || r.summary.at("status") != "ok") {
        ++n_failed;
        const std::string why = (r.summary.count("status") ? r.summary.at("status") : "?") + ": " +
                                (r.summary.count("error") ? r.summary.at("error") : "");
        std::cerr << "study " << s.id << ": run " << r.effective.id() << " " << why << "\n";
        failed += "- " + s.id + ": run " + r.effective.id() + " " + why + "\n";
      }
    psm::io::write_file_atomic(a.out + "/" + s.id + ".failed.md",
                               failed.empty() ? "none\n" : failed);
    psm::io::write_file_atomic(a.out + "/" + s.id + ".title.txt", s.title + "\n");
    psm::io::write_file_atomic(a.out + "/" + s.id + ".csv", study_csv(s, mine));
    std::cout << a.out << "/" << s.id << ".csv: " << s.runs.size() << " runs\n";
    for (size_t t = 0; t < s.tables.size(); ++t) { // study_tables.h
      const std::string base =
          a.out + "/" + s.id + (s.tables[t].name.empty() ? "" : "." + s.tables[t].name);
      psm::io::write_file_atomic(base + ".table.csv", table_csv(s, mine, t));
      psm::io::write_file_atomic(base + ".table.md", table_markdown(s, mine, t));
    }
    if (!s.facts.empty()) { // study_facts.h
      psm::io::write_file_atomic(a.out + "/" + s.id + ".facts.md", facts_markdown(s, mine));
      psm::io::write_file_atomic(a.out + "/" + s.id + ".facts.csv", facts_csv(s, mine));
    }
    if (s.curves)
      psm::io::write_file_atomic(a.out + "/" + s.id + ".curves.dat", curves_dat(s, mine));
    for (const auto& [from, to] : export_files(s, mine, a.out))
      fs::copy_file(from, to, fs::copy_options::overwrite_existing);
    if (s.lines) { // the figure's data and the prose's tables (study_lines.h)
      const std::vector<Line> lines = study_lines(s, mine);
      psm::io::write_file_atomic(a.out + "/" + s.id + ".lines.dat", lines_dat(lines));
      psm::io::write_file_atomic(a.out + "/" + s.id + ".md", lines_markdown(s, lines));
      std::cout << a.out << "/" << s.id << ".lines.dat, .md: " << lines.size() << " lines\n";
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
  if (cmd == "keys") {
    std::cout << keys_table(selected(a), load_summary_schema(a.schema));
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
