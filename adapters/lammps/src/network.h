#pragma once
// The LAMMPS adapter's model of a case (docs/solver-contract.md, "The LAMMPS adapter"): the
// case's particles (meshed by common/mesh exactly as psm meshes them) as atoms, its Delaunay
// edges as harmonic bonds with the normal springs of psm's dem calibration (dem-normal, summed
// over the one or two triangles of an edge), its constraints as atom types held by
// `fix setforce` (with a prescribed displacement already applied to the atom's position) and its
// loads as per-atom forces (`fix addforce` on atom-style variables). Written as a LAMMPS data
// file and input script; the displacements read back from a dump.
#include "common/cases/case_spec.h"
#include "common/mesh/mesh.h"

#include <string>
#include <vector>

namespace psm::lammps {

/// One harmonic bond: LAMMPS energy E = K (r - r0)^2, so K = k / 2 for a spring of stiffness k.
struct Bond {
  int a = 0, b = 0; ///< particle indices (atom ids a + 1, b + 1), a < b
  double k = 0.0;   ///< spring stiffness [N/m] (thickness included): the sum of dem-normal kn
  double r0 = 0.0;  ///< rest length [m]: the distance in the reference mesh
};

/// Atom types: which displacement components are held (fix setforce).
enum AtomType { kFree = 1, kHoldX = 2, kHoldY = 3, kHoldXY = 4 };

struct Network {
  std::vector<mesh::Point> reference; ///< particle positions of the mesh [m]
  std::vector<double> prescribed;     ///< 2 per particle: the prescribed displacement, 0 if free
  std::vector<int> type;              ///< AtomType per particle
  std::vector<double> force;          ///< 2 per particle: the consistent nodal loads [N]
  std::vector<Bond> bonds;            ///< one bond type each (each has its own r0)
};

/// The network of a case. Throws cases::CaseError naming the key for what the adapter does not
/// model: model.features failure, displacement control (vx, vy), outputs.cst_comparison,
/// outputs.curve, a calibration other than dem-normal, a bond of zero stiffness.
Network build_network(const cases::CaseSpec& spec, const mesh::Mesh& mesh);

/// The LAMMPS data file (atom_style bond, 2D, one bond type per bond, every number to 17
/// significant digits; a `Forces` section read into fix property/atom d_fx d_fy).
std::string data_file(const Network& net, const std::string& title);

/// Settings of the minimisation (docs/solver-contract.md: how the tolerance was chosen).
struct MinimizeSettings {
  double force_tolerance = 0.0; ///< ftol of `minimize` [N]: the 2-norm of the force vector
  long max_iterations = 0, max_evaluations = 0;
};
/// The force tolerance the adapter uses: 1e-6 of the load's 2-norm (docs/solver-contract.md).
MinimizeSettings default_settings(const Network& net);

/// The LAMMPS input script: reads `data_path`, minimises (cg, the forcezero line search, etol 0)
/// and writes the final positions to `dump_path` (id x y, 17 significant digits).
std::string input_script(const Network& net, const MinimizeSettings& s,
                         const std::string& data_path, const std::string& dump_path);

/// The displacements (2 per particle) from a dump of `id x y`: position - reference. Throws
/// std::runtime_error naming the file for a malformed dump or a missing atom.
std::vector<double> read_displacements(const std::string& dump_path, const Network& net);

/// What the LAMMPS log says of the minimisation.
struct MinimizeReport {
  std::string stopping_criterion; ///< "force tolerance", "max iterations", "linesearch ..."
  long iterations = -1, evaluations = -1;
  double force_norm_initial = -1.0, force_norm_final = -1.0; ///< [N]
  std::string version;                                       ///< "LAMMPS (29 Sep 2021 - Update 2)"
};
MinimizeReport read_log(const std::string& log_path);

} // namespace psm::lammps
