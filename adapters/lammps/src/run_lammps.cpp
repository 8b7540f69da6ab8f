#include "adapters/lammps/src/run_lammps.h"

#include "adapters/lammps/src/network.h"
#include "common/cases/exact.h"
#include "common/cases/scene.h"
#include "common/cases/scene_summary.h"
#include "common/io/atomic_file.h"
#include "common/io/build_info.h"
#include "common/measure/apparent_moduli.h"
#include "common/mesh/mesh.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace psm::lammps {

namespace fs = std::filesystem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The first line of `path` starting with "ERROR" (LAMMPS's message), else its last line.
std::string lammps_error(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.rfind("ERROR", 0) == 0) return line;
    if (!line.empty()) last = line;
  }
  return last;
}

/// Runs `lmp -in script -log log -screen none -nocite` in `dir`, its output into `out`; the exit
/// status (-1: not started, 128 + n: signal n).
int run_lmp(const std::string& lmp, const std::string& dir, const std::string& out) {
  std::vector<std::string> args = {lmp,          "-in",     "in.lammps", "-log",
                                   "lammps.log", "-screen", "none",      "-nocite"};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(127);
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(127);
    ::dup2(fd, 1), ::dup2(fd, 2);
    ::execv(lmp.c_str(), argv.data());
    ::_exit(127);
  }
  if (pid < 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

} // namespace

std::string lmp_program() {
  if (const char* p = std::getenv("PSM_LMP"); p && *p) return ::access(p, X_OK) == 0 ? p : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const fs::path candidate = fs::path(d.empty() ? "." : d) / "lmp";
    if (fs::is_regular_file(candidate) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate.string();
  }
  return "";
}

void run_case(const cases::CaseSpec& spec, const std::string& dir, bool write_only,
              io::Summary& summary) {
  const auto t0 = std::chrono::steady_clock::now();
  const mesh::Mesh mesh = cases::build_mesh(spec);
  const mesh::MeshQuality q = mesh::quality(mesh);
  summary.set("case", spec.name);
  summary.set("variant", std::string("base"));
  summary.set("solver_code", std::string("lammps"));
  cases::set_scene_summary(summary, spec, mesh, q, cases::distribution_name(spec));
  summary.set("calibration", spec.model.calibration);
  const Network net = build_network(spec, mesh);
  summary.set("n_bonds", static_cast<long>(net.bonds.size()));
  const MinimizeSettings settings = default_settings(net);
  summary.set("lammps_force_tolerance", settings.force_tolerance);
  io::write_file_atomic(dir + "/params.yaml", spec.effective_yaml);
  io::write_file_atomic(dir + "/network.data", data_file(net, spec.name));
  io::write_file_atomic(dir + "/in.lammps",
                        input_script(net, settings, "network.data", "positions.dump"));
  summary.set("setup_seconds", seconds_since(t0));
  summary.set("build", io::build_identity());
  summary.set("threads", 1L); // the Debian lmp has no OPENMP package: one process, one thread
  if (write_only) return;

  const std::string lmp = lmp_program();
  if (lmp.empty())
    throw std::runtime_error("LAMMPS not found: no executable 'lmp' on PATH and PSM_LMP not set "
                             "(scripts/setup.sh installs the Debian package lammps)");
  const auto t1 = std::chrono::steady_clock::now();
  const int rc = run_lmp(lmp, dir, dir + "/lammps.out");
  summary.set("solve_seconds", seconds_since(t1)); // the lmp process, its start included
  if (rc != 0)
    throw std::runtime_error(lmp + " exited with status " + std::to_string(rc) + ": " +
                             lammps_error(dir + "/lammps.out"));
  const MinimizeReport m = read_log(dir + "/lammps.log");
  summary.set("method", std::string("minimization"));
  summary.set("build", io::build_identity() + ", " + m.version);
  summary.set("lammps_stopping_criterion", m.stopping_criterion);
  summary.set("lammps_iterations", m.iterations);
  summary.set("lammps_force_evaluations", m.evaluations);
  summary.set("lammps_force_norm_initial", m.force_norm_initial);
  summary.set("lammps_force_norm_final", m.force_norm_final);
  if (!(m.force_norm_final >= 0.0 && m.force_norm_final <= settings.force_tolerance)) {
    std::ostringstream msg;
    msg << spec.file << ": LAMMPS did not reach static equilibrium: force two-norm "
        << m.force_norm_final << " N > tolerance " << settings.force_tolerance
        << " N (stopping criterion: " << m.stopping_criterion << ", " << m.iterations
        << " iterations; docs/solver-contract.md: the force noise floor)";
    throw std::runtime_error(msg.str());
  }
  const std::vector<double> u = read_displacements(dir + "/positions.dump", net);
  if (spec.outputs.apparent_moduli) {
    const measure::ApparentModuli a = measure::apparent_moduli(spec, mesh, u); // docs/cases.md
    for (const auto& [key, value] : measure::apparent_moduli_quantities(spec, a))
      summary.set(key, value);
  }
  for (const auto& [key, value] : cases::probe_quantities(spec, mesh, u))
    summary.set(key, value);
  if (spec.exact.given())
    for (const auto& [key, value] : cases::norm_quantities(spec, mesh, u))
      summary.set(key, value);
  if (spec.outputs.fields) { // docs/solver-contract.md: field.csv
    io::AtomicFile csv(dir + "/field.csv");
    csv.stream() << "particle,node_tag,x,y,ux,uy\n";
    csv.stream().precision(17);
    for (int i = 0; i < mesh.n_points(); ++i)
      csv.stream() << i << ',' << mesh.node_tag[i] << ',' << mesh.points[i].x << ','
                   << mesh.points[i].y << ',' << u[2 * i] << ',' << u[2 * i + 1] << '\n';
    csv.commit();
  }
  summary.set("status", std::string("ok"));
}

} // namespace psm::lammps
