#pragma once
// The deal.II FEM reference: P1 triangles (FE_SimplexP<2>(1) in an FESystem) on exactly the
// triangles of cases::build_mesh(spec), with the same constraints and loads as the particle
// solver. Stages as in the deal.II tutorials (step-8, step-42): setup_system, assemble_system,
// solve, output_results, run. deal.II stays in fem_problem.cpp (pimpl): this header is cheap.
#include "common/cases/case_spec.h"
#include "common/cases/scene.h"
#include "common/io/curve.h"
#include "common/io/summary.h"
#include "common/mesh/mesh.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace psm::reference_fem {

/// A mesh with its constraints and nodal loads given directly (tests: patch test, manufactured
/// solutions); without it the mesh, constraints and loads are built from the case.
struct MeshWithLoads {
  mesh::Mesh mesh;
  model::Constraints constraints;
  std::vector<double> f_ext; ///< 2 per node, interleaved x, y [N]
};

/// Which solution the run uses (fem.failure_model with auto resolved): none (elastic, one linear
/// solve), mohr_coulomb (incremental Newton) or rankine (sequentially linear analysis).
model::FailureLaw failure_law_of(const cases::CaseSpec& spec);

class FemProblem {
public:
  explicit FemProblem(cases::CaseSpec spec, std::string out_dir = "",
                      std::string variant_id = "base",
                      std::optional<MeshWithLoads> given_mesh = {});
  ~FemProblem();
  FemProblem(const FemProblem&) = delete;
  FemProblem& operator=(const FemProblem&) = delete;

  /// Runs on the ranks of MPI_COMM_WORLD (under mpirun): the elastic analysis on a
  /// parallel::fullydistributed::Triangulation of the same triangles, Trilinos vectors and
  /// matrices, the results gathered to rank 0 (summary(), displacement(), curve() there; only
  /// rank 0 writes the result files). A failure model is refused on more than one rank and runs
  /// the serial code on one. Call before run(), on every rank.
  void distribute();

  /// fem.degree 2 on our own Lagrange triangle (reference_fem/src/lagrange_triangle.h, the
  /// element of fem.degree 3) instead of deal.II's FE_SimplexP<2>(2): the cross-check of the two
  /// (test_high_order.cpp). No effect at degree 1. Call before run().
  void use_own_element();

  /// Prints the progress of an incremental (Mohr-Coulomb) run to stderr: every Newton iteration
  /// with its load time, line-search step, residual norm and the scale its tolerance is relative
  /// to (psm_fem --verbose). Off by default.
  void set_verbose(bool on);

  /// setup_system, then the analysis, then output_results. Throws cases::CaseError for bad input
  /// and std::runtime_error when the analysis fails (Newton after all cutbacks, ...); in a
  /// distributed run every rank throws the same (fem_mpi.h).
  void run();

  /// The run's summary.json (common/io/summary.h: the particle solver's keys where the same).
  const io::Summary& summary() const;
  const mesh::Mesh& mesh() const;
  /// Nodal displacements at the end, 2 per node of mesh(), interleaved x, y [m].
  const std::vector<double>& displacement() const;
  /// The force-displacement curve (outputs.curve, common/io/curve.h); `broken` counts the
  /// cracked (Rankine) or plastic (Mohr-Coulomb) triangles.
  const std::vector<io::CurvePoint>& curve() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace psm::reference_fem
