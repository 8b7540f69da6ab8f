#include "verification/src/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fcntl.h>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace psm::verify {

namespace fs = std::filesystem;
extern "C" char** environ;

namespace {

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

/// Spawns the solver with stdout and stderr to dir/log.txt; kills it after `timeout` seconds.
RunOutcome run_one(const RunSpec& spec, double timeout, const RunnerOptions& opt) {
  RunOutcome r{spec, opt.out_dir + "/" + spec.id(), {}, 0.0};
  fs::create_directories(r.dir);
  const std::string summary_path = r.dir + "/summary.json";
  if (opt.reuse && fs::exists(summary_path)) {
    r.summary = read_summary(summary_path);
    return r;
  }
  fs::remove(summary_path);
  const std::string exe =
      (spec.solver == "psm_fem" ? opt.fem_bin_dir : opt.bin_dir) + "/" + spec.solver;
  std::vector<std::string> args = {exe, "run", opt.cases_dir + "/" + spec.case_name + ".yaml",
                                   "--out", r.dir};
  if (spec.solver == "psm") args.insert(args.end(), {"--threads", "1"});  // runs go in parallel
  for (const auto& [k, v] : spec.overrides) args.insert(args.end(), {"--set", k + "=" + v});
  for (const auto& [k, v] : opt.extra_overrides) args.insert(args.end(), {"--set", k + "=" + v});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const std::string log = r.dir + "/log.txt";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    r.summary = {{"status", "failed"}, {"error", "cannot start " + exe}};
    return r;
  }
  int status = 0;
  bool timed_out = false;
  while (true) {
    const pid_t w = waitpid(pid, &status, WNOHANG);
    if (w == pid) break;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.seconds > timeout) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (timed_out) {
    r.summary = {{"status", "timeout"}, {"error", "killed after " + std::to_string(timeout) + " s"}};
  } else if (WIFSIGNALED(status)) {
    r.summary = {{"status", "crashed"},
                 {"error", "signal " + std::to_string(WTERMSIG(status)) + ": " + first_error_line(log)}};
  } else if (WEXITSTATUS(status) != 0 || !fs::exists(summary_path)) {
    r.summary = {{"status", "failed"},
                 {"error", "exit " + std::to_string(WEXITSTATUS(status)) + ": " + first_error_line(log)}};
  } else {
    r.summary = read_summary(summary_path);
  }
  std::ofstream(r.dir + "/harness.txt") << "status " << r.summary["status"] << "\nseconds "
                                        << r.seconds << "\n";
  return r;
}

}  // namespace

std::vector<RunOutcome> run_all(const std::vector<RunSpec>& specs,
                                const std::vector<double>& timeouts, const RunnerOptions& opt) {
  // Unique runs, in first-seen order.
  std::vector<size_t> unique;
  std::map<std::string, size_t> first;
  for (size_t i = 0; i < specs.size(); ++i)
    if (first.emplace(specs[i].id(), i).second) unique.push_back(i);
  std::vector<RunOutcome> done(unique.size());
  std::atomic<size_t> next{0}, n_done{0};
  std::mutex print;
  const auto t0 = std::chrono::steady_clock::now();
  const auto worker = [&]() {
    for (size_t k; (k = next++) < unique.size();) {
      const size_t i = unique[k];
      done[k] = run_one(specs[i], timeouts[i], opt);
      const size_t finished = ++n_done;
      if (opt.progress) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = elapsed / finished * (unique.size() - finished);
        std::lock_guard<std::mutex> lock(print);
        std::fprintf(stderr, "[%zu/%zu] %6.1f s elapsed, ~%.0f s left: %s %s\n", finished,
                     unique.size(), elapsed, eta, done[k].summary["status"].c_str(),
                     specs[i].id().c_str());
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, opt.jobs); ++j) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  // Back to the caller's order (duplicates share the outcome).
  std::vector<RunOutcome> out;
  for (const RunSpec& s : specs) out.push_back(done[std::distance(
      unique.begin(), std::find_if(unique.begin(), unique.end(),
                                   [&](size_t i) { return specs[i].id() == s.id(); }))]);
  return out;
}

}  // namespace psm::verify
