#include "verification/src/runner.h"

#include "common/io/atomic_file.h"
#include "verification/src/solvers.h"
#include "verification/src/summary_schema.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

namespace psm::verification {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
}

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : bytes)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string file_contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// What a run is: the solver executable (path, size, modification time), the contents of the
/// case file and of the meshes it may read, every override. Two runs with the same key give the
/// same results.
std::string run_key(const RunSpec& spec, const std::vector<std::string>& programs,
                    const RunnerOptions& opt) {
  std::ostringstream key;
  key << "solver " << spec.solver << "\n";
  for (const std::string& exe : programs) { // the executable, then the programs it requires
    struct stat st {};
    if (::stat(exe.c_str(), &st) == 0)
      key << "executable " << exe << " size " << st.st_size << " mtime " << st.st_mtim.tv_sec << "."
          << st.st_mtim.tv_nsec << "\n";
    else
      key << "executable " << exe << " missing\n";
  }
  const fs::path case_file = fs::path(opt.cases_dir) / (spec.case_name + ".yaml");
  std::uint64_t h = fnv1a(file_contents(case_file));
  std::vector<fs::path> meshes;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(opt.cases_dir) / "meshes", ec))
    if (e.is_regular_file()) meshes.push_back(e.path());
  std::sort(meshes.begin(), meshes.end());
  for (const fs::path& m : meshes)
    h = fnv1a(m.filename().string() + file_contents(m), h);
  key << "case " << spec.case_name << " contents " << std::hex << h << std::dec << "\n";
  for (const auto& [k, v] : spec.overrides)
    key << "set " << k << "=" << v << "\n";
  key << "ranks " << std::max(1, spec.ranks) << "\n";
  if (spec.ranks > 1) key << "launcher " << opt.mpiexec << "\n";
  return key.str();
}

/// The solvers print one line per error ("psm: file: key = value: problem"), usage after it.
std::string first_error_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("psm", 0) == 0 && line.find(": ") != std::string::npos) return line;
    if (!line.empty()) last = line;
  }
  return last;
}

void write_outcome(const RunOutcome& r) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "status" << YAML::Value << r.summary.at("status");
  if (r.summary.count("error") && r.summary.at("status") != "ok")
    out << YAML::Key << "error" << YAML::Value << YAML::DoubleQuoted << r.summary.at("error");
  out << YAML::Key << "seconds" << YAML::Value << r.seconds << YAML::EndMap;
  io::write_file_atomic(r.dir + "/outcome.yaml", std::string(out.c_str()) + "\n");
}

/// A finished run of the store (outcome.yaml) whose status a rerun would reproduce.
bool load_finished(RunOutcome& r) {
  const std::string path = r.dir + "/outcome.yaml";
  if (!fs::exists(path)) return false;
  try {
    const YAML::Node n = YAML::LoadFile(path);
    const std::string status = n["status"].Scalar();
    if (status != "ok" && status != "failed" && status != "crashed") return false;
    r.seconds = n["seconds"].as<double>();
    if (status == "ok")
      r.summary = read_summary(r.dir + "/summary.json");
    else
      r.summary = {{"status", status}, {"error", n["error"] ? n["error"].Scalar() : ""}};
    return true;
  } catch (const std::exception&) {
    return false; // unreadable: run it again
  }
}

/// A run whose summary.json does not validate against the schema (docs/solver-contract.md)
/// becomes a failed run whose error names each offending key.
void validate(RunOutcome& r, const RunnerOptions& opt) {
  if (!opt.schema || r.summary.count("status") == 0 || r.summary.at("status") != "ok") return;
  std::vector<std::string> v;
  try {
    v = validate_summary(*opt.schema, read_typed_summary(r.dir + "/summary.json"));
  } catch (const std::exception& e) {
    v = {e.what()};
  }
  if (v.empty()) return;
  std::string text = "summary.json does not validate against " + opt.schema->file + ": ";
  for (size_t i = 0; i < v.size(); ++i)
    text += (i ? "; " : "") + v[i];
  r.summary = {{"status", "failed"}, {"error", text}};
}

/// An exclusive lock on a run of the store, held while it is checked and run.
class RunLock {
public:
  explicit RunLock(const std::string& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ < 0) throw std::runtime_error("cannot open the lock file " + path);
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (errno != EWOULDBLOCK) throw std::runtime_error("cannot lock " + path);
      if (g_signal) return; // interrupted while another process runs it
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    locked_ = true;
  }
  ~RunLock() { ::close(fd_); } // releases the lock
  bool locked() const { return locked_; }

private:
  int fd_;
  bool locked_ = false;
};

/// Starts exe in its own process group, stdout and stderr to log, with the harness's environment
/// plus `env` (NAME=value, each only where the environment does not set NAME); the child is
/// killed when the thread that started it dies (so when the harness dies, even by SIGKILL). -1
/// on failure.
pid_t spawn(const std::string& exe, std::vector<std::string>& args, const std::string& log,
            std::vector<std::string> env = {}) {
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (char** e = environ; *e != nullptr; ++e)
    envp.push_back(*e);
  for (std::string& e : env)
    if (std::getenv(e.substr(0, e.find('=')).c_str()) == nullptr) envp.push_back(e.data());
  envp.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) { // child: async-signal-safe calls only until exec
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(127);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execve(exe.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  if (pid > 0) ::setpgid(pid, pid); // also from here: no race with the first kill
  return pid;
}

/// How a solver's process ended: its wait status, or ended by the harness ("timeout",
/// "interrupted"; empty: it ended by itself).
struct Ended {
  int status = 0;
  std::string by_harness;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Waits for the run; at the timeout or a signal to the harness ends its whole group: mpirun
/// first by SIGTERM (its ranks are in groups of their own, and it ends them on SIGTERM, measured
/// < 1 s), SIGKILL 2 s later if anything is left. Then kills anything the solver left behind in
/// its group.
Ended wait_for(pid_t pid, double timeout, int ranks, std::chrono::steady_clock::time_point t0) {
  Ended e;
  while (::waitpid(pid, &e.status, WNOHANG) != pid) {
    if (e.by_harness.empty() && (g_signal || seconds_since(t0) > timeout)) {
      e.by_harness = g_signal ? "interrupted" : "timeout";
      ::kill(-pid, g_signal || ranks > 1 ? SIGTERM : SIGKILL);
      const auto t_kill = std::chrono::steady_clock::now();
      while (::waitpid(pid, &e.status, WNOHANG) != pid) {
        if (std::chrono::steady_clock::now() - t_kill > std::chrono::seconds(2))
          ::kill(-pid, SIGKILL);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ::kill(-pid, SIGKILL);
  return e;
}

/// The run's summary from how it ended: timeout, interrupted, crashed, failed (exit status or
/// no summary.json), or its summary.json validated against the schema and the registry.
void read_result(RunOutcome& r, const Ended& ended, double timeout, const std::string& log,
                 const std::string& summary_path, const RunnerOptions& opt) {
  const int status = ended.status;
  if (ended.by_harness == "timeout") {
    r.summary = {{"status", "timeout"},
                 {"error", "killed after " + std::to_string(timeout) + " s"}};
  } else if (ended.by_harness == "interrupted") {
    r.summary = {{"status", "interrupted"},
                 {"error", "ended by the harness on signal " + std::to_string(g_signal)}};
  } else if (WIFSIGNALED(status)) {
    r.summary = {
        {"status", "crashed"},
        {"error", "signal " + std::to_string(WTERMSIG(status)) + ": " + first_error_line(log)}};
  } else if (WEXITSTATUS(status) != 0 || !fs::exists(summary_path)) {
    r.summary = {
        {"status", "failed"},
        {"error", "exit " + std::to_string(WEXITSTATUS(status)) + ": " + first_error_line(log)}};
  } else {
    try {
      r.summary = read_summary(summary_path);
      validate(r, opt);
    } catch (const std::exception& e) {
      r.summary = {{"status", "failed"}, {"error", e.what()}};
    }
  }
}

RunOutcome run_one(const RunSpec& spec, const RunSpec& effective, double timeout,
                   const RunnerOptions& opt) {
  RunOutcome r{spec, effective, opt.runs_dir + "/" + effective.id(), {}, 0.0, false};
  if (g_signal) {
    r.summary = {{"status", "interrupted"}, {"error", "not started: the harness was interrupted"}};
    return r;
  }
  fs::create_directories(r.dir);
  RunLock lock(r.dir + ".lock");
  if (!lock.locked()) {
    r.summary = {{"status", "interrupted"}, {"error", "interrupted while waiting for the run"}};
    return r;
  }
  const SolverEntry* solver = solver_registry().find(effective.solver);
  if (!solver) { // checks and baselines are validated against the registry when loaded
    r.summary = {
        {"status", "failed"},
        {"error", "'" + effective.solver + "' is not a solver of " + solver_registry().file}};
    return r;
  }
  std::vector<std::string> args =
      expand_command(*solver, {opt.build_dir, opt.cases_dir + "/" + effective.case_name + ".yaml",
                               r.dir, 1, effective.overrides}); // runs go in parallel: 1 thread
  const std::string exe = args[0];
  std::vector<std::string> programs = {exe};
  for (const std::string& p : solver->requires_programs)
    programs.push_back(find_program(p, opt.build_dir));
  const std::string key = run_key(effective, programs, opt);
  const std::string key_path = r.dir + "/run.key";
  if (opt.reuse && fs::exists(key_path) && file_contents(key_path) == key && load_finished(r)) {
    r.reused = true;
    validate(r, opt); // the schema may be newer than the run
    return r;
  }
  for (const char* stale : {"/summary.json", "/outcome.yaml"})
    fs::remove(r.dir + stale);
  io::write_file_atomic(key_path, key);
  const std::string summary_path = r.dir + "/summary.json";
  std::string launcher = exe;
  std::vector<std::string> env;
  if (effective.ranks > 1) { // as root, and more ranks than cores: both allowed
    launcher = opt.mpiexec;
    args.insert(args.begin(), {launcher, "--allow-run-as-root", "--oversubscribe", "-np",
                               std::to_string(effective.ranks)});
    // Open MPI's ob1 messaging on one machine: no probing of network transports at each start
    env.push_back("OMPI_MCA_pml=ob1");
  }
  const std::string log = r.dir + "/log.txt";
  const auto t0 = std::chrono::steady_clock::now();
  if (effective.ranks > 1 && (opt.mpiexec.empty() || ::access(opt.mpiexec.c_str(), X_OK) != 0)) {
    r.summary = {{"status", "failed"},
                 {"error", "no MPI launcher for a run on " + std::to_string(effective.ranks) +
                               " ranks ('" + opt.mpiexec +
                               "' is not an executable; scripts/setup.sh installs openmpi-bin)"}};
    write_outcome(r);
    return r;
  }
  const pid_t pid = spawn(launcher, args, log, env);
  if (pid < 0) {
    r.summary = {{"status", "failed"}, {"error", "cannot start " + launcher}};
    write_outcome(r);
    return r;
  }
  const Ended ended = wait_for(pid, timeout, effective.ranks, t0);
  r.seconds = seconds_since(t0);
  read_result(r, ended, timeout, log, summary_path, opt);
  write_outcome(r);
  return r;
}

} // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupted() {
  return g_signal;
}

std::vector<RunOutcome> run_all(const std::vector<RunSpec>& specs,
                                const std::vector<double>& timeouts, const RunnerOptions& opt) {
  if (opt.jobs < 1) throw std::invalid_argument("run_all: jobs must be >= 1");
  std::vector<RunSpec> effective = specs;
  for (RunSpec& e : effective) {
    e.overrides.insert(e.overrides.end(), opt.extra_overrides.begin(), opt.extra_overrides.end());
    if (solver_registry().at(e.solver).mpi && e.ranks == 0) e.ranks = opt.ranks; // --ranks
    if (e.ranks == 1) e.ranks = 0; // one process either way: one run
  }
  // Unique runs, in first-seen order; a duplicate takes the longest timeout asked for.
  std::vector<size_t> unique;
  std::map<std::string, size_t> slot; // effective id -> index into unique
  std::vector<double> timeout;
  std::vector<size_t> slot_of(specs.size());
  for (size_t i = 0; i < specs.size(); ++i) {
    const auto [it, inserted] = slot.emplace(effective[i].id(), unique.size());
    if (inserted)
      unique.push_back(i), timeout.push_back(timeouts[i]);
    else
      timeout[it->second] = std::max(timeout[it->second], timeouts[i]);
    slot_of[i] = it->second;
  }
  std::vector<RunOutcome> done(unique.size());
  std::atomic<size_t> next{0}, n_done{0};
  std::mutex print;
  const auto t0 = std::chrono::steady_clock::now();
  const auto worker = [&]() {
    for (size_t k; (k = next++) < unique.size();) {
      const size_t i = unique[k];
      done[k] = run_one(specs[i], effective[i], timeout[k], opt);
      const size_t finished = ++n_done;
      if (opt.progress) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = elapsed / finished * (unique.size() - finished);
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "[%zu/%zu] %6.1f s elapsed, ~%.0f s left: %s%s %s\n", finished,
                     unique.size(), elapsed, eta, done[k].summary["status"].c_str(),
                     done[k].reused ? " (reused)" : "", effective[i].id().c_str());
      }
    }
  };
  std::vector<std::thread> pool;
  const int n_threads = std::min<int>(opt.jobs, std::max<size_t>(1, unique.size()));
  for (int j = 0; j < n_threads; ++j)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();
  // Back to the caller's order (duplicates share the outcome, each with its own spec).
  std::vector<RunOutcome> out;
  for (size_t i = 0; i < specs.size(); ++i) {
    out.push_back(done[slot_of[i]]);
    out.back().spec = specs[i];
  }
  return out;
}

} // namespace psm::verification
