#include "reference_fem/src/fem_mpi.h"

#include "common/cases/case_spec.h"
#include "common/cli/cli.h"
#include "common/io/run_folder.h"
#include "common/mesh/mesh.h"

#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <deal.II/base/mpi.h>
#include <deal.II/base/multithread_info.h>

namespace psm::reference_fem::mpi {

namespace {

struct State {
  int* argc = nullptr;
  char*** argv = nullptr;
  std::optional<dealii::Utilities::MPI::MPI_InitFinalize> mpi;
};

State& state() {
  static State s;
  return s;
}

bool initialized() {
  int done = 0;
  MPI_Initialized(&done);
  return done != 0;
}

} // namespace

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

Session::Session(int& argc, char**& argv) {
  State& s = state();
  s.argc = &argc;
  s.argv = &argv;
  dealii::MultithreadInfo::set_thread_limit(1); // one thread per process, MPI or not
  if (launched()) ensure_initialized();
}

Session::~Session() {
  state().mpi.reset(); // MPI_Finalize (and PETSc's) while deal.II's memory pools still exist
}

void ensure_initialized() {
  if (initialized()) return;
  State& s = state();
  if (s.argc == nullptr) throw std::logic_error("psm::reference_fem::mpi: no Session in main");
  if (!launched()) {
    // One process and no launcher: Open MPI need not start its daemon (orted) for a singleton
    // nor probe the network transports (measured: MPI_Init 0.57 s -> 0.05 s).
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    setenv("OMPI_MCA_pml", "ob1", 0);
  }
  s.mpi.emplace(*s.argc, *s.argv, 1);
}

int n_ranks() {
  return initialized() ? static_cast<int>(dealii::Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD))
                       : 1;
}

int rank() {
  return initialized() ? static_cast<int>(dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD))
                       : 0;
}

void collectively(const std::function<void()>& stage) {
  if (n_ranks() == 1) {
    stage();
    return;
  }
  std::vector<std::string> failure; // kind, then the message (or the CaseError's fields)
  try {
    stage();
  } catch (const cases::CaseError& e) {
    failure = {"case", e.file(), e.key(), e.value(), e.problem()};
  } catch (const mesh::MeshError& e) {
    failure = {"mesh", e.what()};
  } catch (const io::OutputError& e) {
    failure = {"output", e.what()};
  } catch (const std::exception& e) {
    failure = {"run", e.what()};
  }
  const MPI_Comm comm = MPI_COMM_WORLD;
  const auto n = static_cast<unsigned int>(n_ranks());
  const unsigned int first =
      dealii::Utilities::MPI::min(failure.empty() ? n : static_cast<unsigned int>(rank()), comm);
  if (first == n) return;
  // The lowest failing rank's fields, joined by NUL, to every rank.
  std::string joined;
  for (const std::string& f : failure)
    joined.append(f).push_back('\0');
  joined = broadcast(joined, static_cast<int>(first));
  failure.clear();
  for (std::size_t at = 0; at < joined.size();) {
    const std::size_t end = joined.find('\0', at);
    failure.push_back(joined.substr(at, end - at));
    at = end + 1;
  }
  std::string& message = failure.back(); // the problem, or the whole message
  if (first != 0) message.append(" (on rank ").append(std::to_string(first)).append(")");
  if (failure[0] == "case") throw cases::CaseError(failure[1], failure[2], failure[3], message);
  if (failure[0] == "mesh") throw mesh::MeshError(message);
  if (failure[0] == "output") throw io::OutputError(message);
  throw std::runtime_error(message);
}

std::string broadcast(const std::string& text, int root) {
  if (!initialized()) return text;
  std::string s = text;
  unsigned long size = s.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG, root, MPI_COMM_WORLD);
  s.resize(size);
  MPI_Bcast(s.data(), static_cast<int>(size), MPI_CHAR, root, MPI_COMM_WORLD);
  return s;
}

void run_into_folder(const std::string& out, const std::string& case_name,
                     const std::function<void(const std::string& dir)>& run,
                     const std::function<io::Summary()>& summary) {
  if (n_ranks() == 1 || out.empty()) {
    cli::run_into_folder(out, case_name, run, summary);
    return;
  }
  std::optional<io::RunFolder> folder; // rank 0 only
  collectively([&] {
    if (rank() == 0) folder.emplace(out);
  });
  const std::string dir = broadcast(folder ? folder->path() : std::string());
  try {
    run(dir);
  } catch (const std::exception& e) {
    if (folder) {
      io::Summary s = summary();
      if (!s.find("case")) s.set("case", case_name);
      folder->fail(s, e.what());
    }
    throw;
  }
  collectively([&] { // every rank has closed its files (the last stage was collective)
    if (folder) folder->commit();
  });
}

} // namespace psm::reference_fem::mpi
