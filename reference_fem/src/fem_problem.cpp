#include "common/cases/exact.h"
#include "common/io/build_info.h"
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/numerics/matrix_tools.h>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

Vec4 stress_of(const Mat4& d, const Vec4& e) {
  Vec4 s{};
  for (int i = 0; i < 4; ++i)
    s[i] = d[i][0] * e[0] + d[i][1] * e[1] + d[i][3] * e[3];
  return s;
}

model::FailureLaw failure_law_of(const cases::CaseSpec& spec) {
  if (spec.fem.failure_model != model::FailureLaw::automatic) return spec.fem.failure_model;
  return spec.model.features == model::Features::failure ? model::FailureLaw::mohr_coulomb
                                                         : model::FailureLaw::none;
}

FemProblem::FemProblem(cases::CaseSpec spec, std::string out_dir, std::string variant_id,
                       std::optional<MeshWithLoads> given_mesh)
    : impl_(std::make_unique<Impl>()) {
  impl_->input.spec = std::move(spec);
  impl_->input.out_dir = std::move(out_dir);
  impl_->input.variant_id = std::move(variant_id);
  impl_->input.given_mesh = std::move(given_mesh);
}
FemProblem::~FemProblem() = default;

const io::Summary& FemProblem::summary() const {
  return impl_->out.summary;
}
const mesh::Mesh& FemProblem::mesh() const {
  return impl_->disc.mesh;
}
const std::vector<double>& FemProblem::displacement() const {
  return impl_->out.u_node;
}
const std::vector<io::CurvePoint>& FemProblem::curve() const {
  return impl_->out.curve;
}

void FemProblem::use_own_element() {
  impl_->input.prefer_own = true;
}

void FemProblem::distribute() {
  mpi::ensure_initialized();
  impl_->input.distributed = true;
}

void FemProblem::set_verbose(bool on) {
  impl_->input.verbose = on;
}

void FemProblem::run() {
  Impl& p = *impl_;
  const model::FailureLaw law = failure_law_of(p.input.spec);
  if (p.input.distributed && law != model::FailureLaw::none) {
    const int n = mpi::n_ranks();
    if (n > 1)
      throw cases::CaseError(
          p.input.spec.file, "fem.failure_model",
          p.input.spec.fem.failure_model == model::FailureLaw::automatic
              ? "auto (mohr-coulomb: model.features is failure)"
              : std::string(model::name_of(p.input.spec.fem.failure_model)),
          "runs on one MPI rank only (the Newton iterations of Mohr-Coulomb and the sequentially "
          "linear analysis of Rankine are serial), and this run has " +
              std::to_string(n) +
              " ranks: run it without mpirun or with -np 1 (valid on several ranks: none, or "
              "auto with model.features: elastic)");
    p.input.distributed = false; // one rank: the serial code
  }
  if (p.input.distributed && p.input.spec.fem.degree > 1) {
    const int n = mpi::n_ranks();
    if (n > 1)
      throw cases::CaseError(
          p.input.spec.file, "fem.degree", std::to_string(p.input.spec.fem.degree),
          "runs on one MPI rank only (degrees 2 and 3 are set up on the serial mesh, "
          "fem_elastic_high.cpp and fem_elastic_lagrange.cpp), and this run has " +
              std::to_string(n) +
              " ranks: run it without mpirun or with -np 1 (valid on several ranks: 1)");
    p.input.distributed = false; // one rank: the serial code
  }
  const auto t0 = p.input.started = std::chrono::steady_clock::now();
  p.setup_system();
  p.out.summary.set("setup_seconds", seconds_since(t0));
  const auto t1 = std::chrono::steady_clock::now();
  switch (law) {
  case model::FailureLaw::automatic: // failure_law_of resolves it
    throw std::logic_error("fem.failure_model auto was not resolved");
  case model::FailureLaw::none:
    if (p.disc.fe_high)
      p.run_elastic_high_order();
    else if (p.disc.own)
      p.run_elastic_lagrange();
    else if (p.input.distributed)
      p.run_elastic_distributed();
    else
      p.run_elastic();
    break;
  case model::FailureLaw::mohr_coulomb:
    p.run_mohr_coulomb();
    break;
  case model::FailureLaw::rankine:
    p.run_rankine_sla();
    break;
  }
  p.record_reactions();
  p.out.summary.set("static_assemble_seconds", p.sys.timings.assemble);
  p.out.summary.set("static_solve_seconds", p.sys.timings.solve);
  p.out.summary.set("linear_solves", p.sys.timings.solves);
  p.out.summary.set("solve_seconds", seconds_since(t1));
  if (p.input.spec.exact.given() && law == model::FailureLaw::none) {
    // The error norms against the closed form, the particle solver's function (common/norms);
    // a distributed run has the field (u_node) on rank 0 only.
    const auto t2 = std::chrono::steady_clock::now();
    mpi::collectively([&] {
      if (p.input.distributed && mpi::rank() != 0) return;
      for (const auto& [key, value] :
           p.disc.fe_high ? p.high_order_norms()
           : p.disc.own   ? p.lagrange_norms()
                          : cases::norm_quantities(p.input.spec, p.disc.mesh, p.out.u_node))
        p.out.summary.set(key, value);
    });
    p.out.summary.set("norms_seconds", seconds_since(t2));
  }
  p.out.summary.set("wall_seconds", seconds_since(t0));
  p.out.summary.set("status", std::string("ok"));
  p.out.summary.set("build", io::build_identity());
  p.output_results();
}

// ---- assemble_system --------------------------------------------------------------------------

void element_stiffness(const CellData& c, const Mat4& d, dealii::FullMatrix<double>& k) {
  constexpr int r[3] = {0, 1, 3};            // Voigt rows of eps_xx, eps_yy, gamma_xy
  std::array<std::array<double, 6>, 3> db{}; // D B
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 6; ++j)
      db[i][j] = d[r[i]][0] * c.b[0][j] + d[r[i]][1] * c.b[1][j] + d[r[i]][3] * c.b[2][j];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) // Eq. K_e = B^T D B A t
      k(i, j) = (c.b[0][i] * db[0][j] + c.b[1][i] * db[1][j] + c.b[2][i] * db[2][j]) * c.weight;
}

void FemProblem::Impl::assemble_system(const std::vector<Mat4>& tangents,
                                       const std::vector<Vec4>& stresses) {
  const auto t0 = std::chrono::steady_clock::now();
  sys.matrix = 0.0;
  sys.rhs = 0.0;
  dealii::FullMatrix<double> k(6, 6);
  for (std::size_t ci = 0; ci < disc.cells.size(); ++ci) {
    const CellData& c = disc.cells[ci];
    element_stiffness(c, tangents[ci], k);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        sys.matrix.add(c.dofs[i], c.dofs[j], k(i, j));
    add_element_forces(c, stresses[ci], sys.rhs);
  }
  sys.timings.assemble += seconds_since(t0);
}

Vec4 FemProblem::Impl::cell_strain(const CellData& c, const dealii::Vector<double>& u) const {
  return strain_of(c, u);
}

void FemProblem::Impl::internal_forces(const std::vector<Vec4>& stresses,
                                       dealii::Vector<double>& f) const {
  f.reinit(disc.dof_handler.n_dofs());
  for (std::size_t ci = 0; ci < disc.cells.size(); ++ci)
    add_element_forces(disc.cells[ci], stresses[ci], f);
}

// ---- solve ------------------------------------------------------------------------------------

void initialize_amg(dealii::TrilinosWrappers::PreconditionAMG& amg,
                    const dealii::TrilinosWrappers::SparseMatrix& k,
                    const dealii::DoFHandler<2>& dof_handler) {
  std::vector<std::vector<bool>> modes;
  dealii::DoFTools::extract_constant_modes(dof_handler, dealii::ComponentMask(), modes);
  initialize_amg(amg, k, modes);
}

void initialize_amg(dealii::TrilinosWrappers::PreconditionAMG& amg,
                    const dealii::TrilinosWrappers::SparseMatrix& k,
                    const std::vector<std::vector<bool>>& modes) {
  // CG with Trilinos ML smoothed aggregation, the rigid-body translations as constant modes.
  dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
  data.constant_modes = modes;
  data.elliptic = true;
  data.higher_order_elements = false;
  data.smoother_sweeps = 2;
  data.aggregation_threshold = 0.02;
  amg.initialize(k, data);
}

void FemProblem::Impl::solve(const std::map<global_dof_index, double>& values,
                             dealii::Vector<double>& x) {
  const auto t0 = std::chrono::steady_clock::now();
  x.reinit(sys.rhs.size());
  dealii::MatrixTools::apply_boundary_values(values, sys.matrix, x, sys.rhs, true);
  if (sys.solver == model::LinearSolver::direct) {
    // UMFPACK "solves" a numerically singular matrix too: its failure (a message of 30 lines)
    // and a solution that does not satisfy K x = b are both reported as a singular stiffness.
    const std::string singular =
        input.spec.file + ": the stiffness is singular (a mechanism, a piece without support, or "
                          "values beyond double precision: check E, the loads and the coordinates)";
    try {
      dealii::SparseDirectUMFPACK direct;
      direct.initialize(sys.matrix);
      direct.vmult(x, sys.rhs);
    } catch (const std::exception&) {
      throw std::runtime_error(singular + "; UMFPACK failed");
    }
    dealii::Vector<double> r(x.size());
    const double residual = sys.matrix.residual(r, x, sys.rhs);
    if (!(residual <= 1e-6 * sys.rhs.l2_norm() + 1e-300))
      throw std::runtime_error(singular + "; relative residual of the direct solve " +
                               std::to_string(residual / sys.rhs.l2_norm()));
  } else {
    mpi::ensure_initialized(); // Trilinos needs MPI (a serial run: an isolated singleton)
    dealii::TrilinosWrappers::SparseMatrix k;
    k.reinit(sys.matrix);
    dealii::TrilinosWrappers::PreconditionAMG amg;
    if (disc.own) { // dof 2 node + component
      std::vector<std::vector<bool>> modes(2, std::vector<bool>(x.size(), false));
      for (std::size_t d = 0; d < x.size(); ++d)
        modes[d % 2][d] = true;
      initialize_amg(amg, k, modes);
    } else {
      initialize_amg(amg, k, disc.dof_handler);
    }
    for (const auto& [d, v] : values)
      x[d] = v;
    dealii::SolverControl control(10000, input.spec.fem.solver_tolerance * sys.rhs.l2_norm());
    dealii::SolverCG<dealii::Vector<double>> cg(control);
    cg.solve(k, x, sys.rhs, amg);
    out.summary.set("cg_iterations", static_cast<long>(control.last_step()));
  }
  for (const auto& [d, v] : values)
    x[d] = v;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw std::runtime_error(input.spec.file +
                               ": the linear solve gave a non-finite displacement "
                               "(singular stiffness: a mechanism or a fully cracked section)");
  sys.timings.solve += seconds_since(t0);
  ++sys.timings.solves;
}

} // namespace psm::reference_fem
