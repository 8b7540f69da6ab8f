// Elasticity on the ranks of MPI_COMM_WORLD, as in deal.II step-40: the case's triangles in a
// parallel::fullydistributed::Triangulation (rank 0 builds the serial triangulation and
// partitions it with METIS; each rank receives its cells and a layer of ghost cells), Trilinos
// vectors and matrices, CG with ML AMG (or Amesos KLU for fem.linear_solver direct), the
// displacements, internal forces and each triangle's rank gathered to rank 0 in particle and
// triangle order (rank 0 writes the files, as a serial run). Every stage runs through
// mpi::collectively: a failure on one rank is a failure on all. Cell k of the serial run is the
// cell of coarse id k here (triangle k of the mesh).
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

namespace psm::reference_fem {

using dealii::types::global_dof_index;
using TrilinosVector = dealii::TrilinosWrappers::MPI::Vector;

struct Distributed {
  MPI_Comm comm = MPI_COMM_WORLD;
  dealii::Triangulation<2> serial; ///< rank 0, until it is distributed
  dealii::parallel::fullydistributed::Triangulation<2> triangulation{MPI_COMM_WORLD};
  dealii::DoFHandler<2> dof_handler;
  dealii::IndexSet owned, relevant;
  dealii::AffineConstraints<double> prescribed; ///< the displacements at the end of the loading
  dealii::TrilinosWrappers::SparseMatrix system_matrix;
  TrilinosVector solution, system_rhs, ghosted_solution;
  std::vector<CellData> cells;            ///< the locally owned cells
  std::vector<std::size_t> cell_triangle; ///< of each: its triangle of the mesh
  std::vector<Vec4> cell_stress;          ///< of each [Pa]
  std::vector<long> node_of_relevant;     ///< per locally relevant dof: 2 particle + component
};

void DistributedDeleter::operator()(Distributed* d) const {
  delete d;
}

namespace {

/// The mesh node of triangle `tri` at vertex position p (the coordinates are copied, not
/// computed: equal bit for bit).
int node_at(const mesh::Mesh& mesh, const std::array<int, 3>& tri, const dealii::Point<2>& p) {
  for (int n : tri)
    if (mesh.points[n].x == p[0] && mesh.points[n].y == p[1]) return n;
  throw std::logic_error("a distributed cell's vertex is not a node of its mesh triangle");
}

/// The concatenation of every rank's `mine` on rank 0 (empty elsewhere).
std::vector<double> gather_to_rank_0(const std::vector<double>& mine, MPI_Comm comm) {
  const int n_ranks = static_cast<int>(dealii::Utilities::MPI::n_mpi_processes(comm));
  int count = static_cast<int>(mine.size());
  std::vector<int> counts(n_ranks), offsets(n_ranks, 0);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  for (int r = 1; r < n_ranks; ++r)
    offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(dealii::Utilities::MPI::this_mpi_process(comm) == 0
                              ? static_cast<std::size_t>(offsets.back() + counts.back())
                              : 0);
  MPI_Gatherv(mine.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE,
              0, comm);
  return all;
}

} // namespace

// ---- setup_system -----------------------------------------------------------------------------

void FemProblem::Impl::setup_distributed() {
  dist.reset(new Distributed);
  Distributed& d = *dist;
  const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(d.comm);
  auto t0 = std::chrono::steady_clock::now();
  mpi::collectively([&] {
    if (dealii::Utilities::MPI::this_mpi_process(d.comm) != 0) return;
    make_triangulation(d.serial);
    dealii::GridTools::partition_triangulation(n_ranks, d.serial); // METIS
  });
  out.summary.set("partition_seconds", seconds_since(t0));
  t0 = std::chrono::steady_clock::now();
  mpi::collectively([&] {
    // Rank 0 describes each rank's cells (its own and a ghost layer) and sends them.
    const auto description = dealii::TriangulationDescription::Utilities::
        create_description_from_triangulation_in_groups<2, 2>(
            [&](dealii::Triangulation<2>& t) { t = std::move(d.serial); },
            [](dealii::Triangulation<2>&, const MPI_Comm, const unsigned int) {}, d.comm,
            static_cast<int>(n_ranks));
    d.triangulation.create_triangulation(description);
    d.dof_handler.reinit(d.triangulation);
    d.dof_handler.distribute_dofs(disc.fe);
    d.owned = d.dof_handler.locally_owned_dofs();
    dealii::DoFTools::extract_locally_relevant_dofs(d.dof_handler, d.relevant);
  });
  out.summary.set("distribute_seconds", seconds_since(t0));
  mpi::collectively([&] {
    dealii::FEValues<2> fe_values(disc.mapping, disc.fe, disc.quadrature,
                                  dealii::update_gradients | dealii::update_JxW_values);
    std::vector<global_dof_index> local(disc.fe.n_dofs_per_cell());
    d.node_of_relevant.assign(d.relevant.n_elements(), -1);
    for (const auto& cell : d.dof_handler.active_cell_iterators()) {
      if (cell->is_artificial()) continue;
      const std::size_t k = cell->id().get_coarse_cell_id();
      if (k >= disc.mesh.triangles.size())
        throw std::logic_error("a distributed cell has no triangle");
      cell->get_dof_indices(local);
      for (unsigned int i = 0; i < disc.fe.n_dofs_per_cell(); ++i) {
        const auto [comp, vertex] = disc.fe.system_to_component_index(i);
        const int n = node_at(disc.mesh, disc.mesh.triangles[k], cell->vertex(vertex));
        d.node_of_relevant[d.relevant.index_within_set(local[i])] = 2L * n + comp;
      }
      if (!cell->is_locally_owned()) continue;
      fe_values.reinit(cell);
      CellData c;
      fill_strain_operator(fe_values, disc.fe, input.spec.geometry.thickness, c);
      std::copy(local.begin(), local.end(), c.dofs.begin());
      d.cells.push_back(c);
      d.cell_triangle.push_back(k);
    }
    // The prescribed displacements at the end of the loading, on the locally relevant dofs.
    std::vector<double> value(2 * disc.mesh.points.size(),
                              std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < disc.constraints.dofs.size(); ++k)
      value[disc.constraints.dofs[k]] =
          disc.constraints.values[k] +
          (disc.constraints.velocities.size() > k ? disc.constraints.velocities[k] : 0.0) *
              input.spec.loading.duration;
    d.prescribed.reinit(d.relevant);
    for (std::size_t i = 0; i < d.relevant.n_elements(); ++i) {
      if (d.node_of_relevant[i] < 0) throw std::logic_error("a relevant dof has no node");
      const double v = value[d.node_of_relevant[i]];
      if (std::isnan(v)) continue;
      const global_dof_index dof = d.relevant.nth_index_in_set(i);
      d.prescribed.add_line(dof);
      d.prescribed.set_inhomogeneity(dof, v);
    }
    d.prescribed.close();
    describe_setup(static_cast<long>(d.dof_handler.n_dofs()));
  });
}

// ---- the elastic run: assemble_system, solve, results gathered to rank 0 -----------------------

void FemProblem::Impl::run_elastic_distributed() {
  Distributed& d = *dist;
  const auto d_of = [&](std::size_t triangle) -> const Mat4& {
    return mat.region_d.at(disc.mesh.region.empty() ? 0 : disc.mesh.region[triangle]);
  };
  mpi::collectively([&] { // assemble_system: K u = f_ext with u = the prescribed values
    const auto t0 = std::chrono::steady_clock::now();
    dealii::DynamicSparsityPattern dsp(d.relevant);
    dealii::DoFTools::make_sparsity_pattern(d.dof_handler, dsp, d.prescribed, false);
    dealii::SparsityTools::distribute_sparsity_pattern(dsp, d.owned, d.comm, d.relevant);
    d.system_matrix.reinit(d.owned, d.owned, dsp, d.comm);
    d.system_rhs.reinit(d.owned, d.comm);
    dealii::FullMatrix<double> k(6, 6);
    dealii::Vector<double> zero(6);
    std::vector<global_dof_index> dofs(6);
    for (std::size_t i = 0; i < d.cells.size(); ++i) {
      element_stiffness(d.cells[i], d_of(d.cell_triangle[i]), k);
      dofs.assign(d.cells[i].dofs.begin(), d.cells[i].dofs.end());
      d.prescribed.distribute_local_to_global(k, zero, dofs, d.system_matrix, d.system_rhs);
    }
    for (const global_dof_index dof : d.owned) // the nodal loads on the free dofs
      if (!d.prescribed.is_constrained(dof))
        d.system_rhs(dof) += disc.f_node[d.node_of_relevant[d.relevant.index_within_set(dof)]];
    d.system_matrix.compress(dealii::VectorOperation::add);
    d.system_rhs.compress(dealii::VectorOperation::add);
    sys.timings.assemble += seconds_since(t0);
  });
  mpi::collectively([&] { // solve
    const auto t0 = std::chrono::steady_clock::now();
    d.solution.reinit(d.owned, d.comm);
    if (sys.solver ==
        model::LinearSolver::direct) { // the matrix gathered to one rank: for checks, not for size
      dealii::SolverControl control(1, 0.0);
      dealii::TrilinosWrappers::SolverDirect direct(
          control, dealii::TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"));
      direct.solve(d.system_matrix, d.solution, d.system_rhs);
      out.summary.set("direct_solver", std::string("Amesos_Klu"));
    } else {
      dealii::TrilinosWrappers::PreconditionAMG amg;
      initialize_amg(amg, d.system_matrix, d.dof_handler);
      dealii::SolverControl control(10000,
                                    input.spec.fem.solver_tolerance * d.system_rhs.l2_norm());
      dealii::SolverCG<TrilinosVector> cg(control);
      cg.solve(d.system_matrix, d.solution, d.system_rhs, amg);
      out.summary.set("cg_iterations", static_cast<long>(control.last_step()));
    }
    d.prescribed.distribute(d.solution);
    d.ghosted_solution.reinit(d.owned, d.relevant, d.comm);
    d.ghosted_solution = d.solution;
    bool finite = true;
    for (const global_dof_index dof : d.owned)
      finite = finite && std::isfinite(d.solution(dof));
    if (dealii::Utilities::MPI::min(finite ? 1 : 0, d.comm) == 0)
      throw std::runtime_error(input.spec.file +
                               ": the linear solve gave a non-finite displacement "
                               "(singular stiffness: a mechanism)");
    sys.timings.solve += seconds_since(t0);
    ++sys.timings.solves;
  });
  std::vector<double> f_int_gathered; // rank 0: node order
  mpi::collectively([&] { // stresses, internal forces; u and f_int of each owned dof to rank 0
    TrilinosVector f_int;
    f_int.reinit(d.owned, d.relevant, d.comm, true); // ghosts writable: summed by compress
    d.cell_stress.resize(d.cells.size());
    for (std::size_t i = 0; i < d.cells.size(); ++i) {
      d.cell_stress[i] =
          stress_of(d_of(d.cell_triangle[i]), strain_of(d.cells[i], d.ghosted_solution));
      add_element_forces(d.cells[i], d.cell_stress[i], f_int);
    }
    f_int.compress(dealii::VectorOperation::add);
    std::vector<double> mine; // node entry, u, f_int
    mine.reserve(3 * d.owned.n_elements());
    for (const global_dof_index dof : d.owned)
      mine.insert(mine.end(),
                  {static_cast<double>(d.node_of_relevant[d.relevant.index_within_set(dof)]),
                   d.solution(dof), f_int(dof)});
    const std::vector<double> all = gather_to_rank_0(mine, d.comm);
    const unsigned int rank = dealii::Utilities::MPI::this_mpi_process(d.comm);
    std::vector<double> owned_cells; // triangle, rank
    for (const std::size_t t : d.cell_triangle)
      owned_cells.insert(owned_cells.end(), {static_cast<double>(t), static_cast<double>(rank)});
    const std::vector<double> cell_owner = gather_to_rank_0(owned_cells, d.comm);
    if (rank != 0) return;
    out.cell_rank.assign(disc.mesh.triangles.size(), -1.0);
    for (std::size_t j = 0; j < cell_owner.size(); j += 2)
      out.cell_rank.at(static_cast<std::size_t>(cell_owner[j])) = cell_owner[j + 1];
    if (std::count(out.cell_rank.begin(), out.cell_rank.end(), -1.0) != 0)
      throw std::logic_error("the gathered cells are not the mesh's triangles");
    const std::size_t n = 2 * disc.mesh.points.size();
    if (all.size() != 3 * n) throw std::logic_error("the gathered dofs are not the mesh's");
    out.u_node.assign(n, 0.0);
    f_int_gathered.assign(n, 0.0);
    for (std::size_t j = 0; j < all.size(); j += 3) {
      const auto entry = static_cast<std::size_t>(all[j]);
      out.u_node.at(entry) = all[j + 1];
      f_int_gathered.at(entry) = all[j + 2];
    }
  });
  mpi::collectively([&] { // rank 0: residual, curve, peak, apparent moduli
    if (dealii::Utilities::MPI::this_mpi_process(d.comm) == 0) finish_elastic(f_int_gathered);
  });
}

} // namespace psm::reference_fem
