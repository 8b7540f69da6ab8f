#pragma once
// One run of a case through LAMMPS (docs/solver-contract.md, "The LAMMPS adapter"): the network
// written into the run folder (network.data, in.lammps), `lmp` run there to static equilibrium,
// the displacements read back and measured with the same functions as psm (common/cases), the
// contract's files written (summary.json, field.csv).
#include "common/cases/case_spec.h"
#include "common/io/summary.h"

#include <string>

namespace psm::lammps {

/// The LAMMPS executable: $PSM_LMP if set, else `lmp` found on PATH ("" if none).
std::string lmp_program();

/// Runs the case into `dir` (which exists), filling `summary` as it goes (so a failure keeps
/// what was measured). `write_only`: the data file and input script only, LAMMPS not run.
/// Throws cases::CaseError for what the adapter does not model (exit 2), std::runtime_error when
/// LAMMPS fails or does not reach the force tolerance (exit 1).
void run_case(const cases::CaseSpec& spec, const std::string& dir, bool write_only,
              io::Summary& summary);

} // namespace psm::lammps
