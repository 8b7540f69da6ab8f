#pragma once
// MPI for psm_fem, initialised only when a run needs it. Under an MPI launcher (mpirun, mpiexec,
// srun) every rank initialises it at start; a serial run initialises it only where Trilinos
// needs it (CG + AMG), so a direct (UMFPACK) run never pays for it. No deal.II in this header.
#include "common/io/summary.h"

#include <functional>
#include <string>

namespace psm::reference_fem::mpi {

/// True when this process was started by an MPI launcher (Open MPI, MPICH/Hydra, PMIx, Slurm
/// set their rank variables in the environment).
bool launched();

/// The MPI session of a program (one, in main): limits deal.II to one thread per process and
/// initialises MPI at once if launched(), else at the first ensure_initialized(); finalises MPI
/// (if it was initialised here) when it goes out of scope, before deal.II's static objects.
class Session {
public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

/// Initialises MPI if it is not yet (deal.II's MPI_InitFinalize: MPI, PETSc, p4est, Zoltan).
/// A serial process becomes an isolated singleton (no Open MPI daemon, no network probing)
/// unless the environment already says otherwise.
void ensure_initialized();

int n_ranks(); ///< of MPI_COMM_WORLD; 1 without MPI
int rank();    ///< in MPI_COMM_WORLD; 0 without MPI

/// Runs one stage of a distributed run on every rank and agrees on its outcome: if it threw on
/// any rank, every rank throws the same exception (that of the lowest failing rank, with its
/// message and type: cases::CaseError, mesh::MeshError, io::OutputError, else std::runtime_error),
/// so no rank is left waiting in a collective call for one that failed. Collective calls inside
/// `stage` must throw on all ranks or on none (deal.II's and Trilinos' do); rank-local checks go
/// last.
void collectively(const std::function<void()>& stage);

/// `text` of rank `root` on every rank (MPI_Bcast; `text` itself where MPI is not initialised).
std::string broadcast(const std::string& text, int root = 0);

/// cli::run_into_folder (common/cli/cli.h) for the ranks of one run: rank 0 checks and locks
/// `out` and makes its temporary folder (an io::OutputError there is every rank's), every rank
/// runs `run` with that folder (each writes its part: rank 0 the result files, all of them
/// mesh.vtu through MPI I/O), and rank 0 puts it in place, or writes the failed summary when
/// `run` threw (on every rank: its stages are collective), the exception going on. On one rank
/// and without MPI, cli::run_into_folder itself.
void run_into_folder(const std::string& out, const std::string& case_name,
                     const std::function<void(const std::string& dir)>& run,
                     const std::function<io::Summary()>& summary);

} // namespace psm::reference_fem::mpi
