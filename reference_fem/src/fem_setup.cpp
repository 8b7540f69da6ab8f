// setup_system: the scene (mesh, constraints, loads, materials), the serial triangulation of
// exactly the mesh's triangles, the dofs and each cell's strain operator (P1; fem.degree 2 in
// fem_elastic_high.cpp, 3 in fem_elastic_lagrange.cpp); the summary's set-up keys. The distributed
// set-up is in fem_distributed.cpp.
#include "common/cases/scene_summary.h"
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <string>

#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

// ---- setup_system -----------------------------------------------------------------------------

namespace {

// D (4x4 with the zz row: plane strain carries sigma_zz) of an isotropic material.
Mat4 elasticity_of(const model::Material& m) {
  const double e = m.youngs_modulus, nu = m.poissons_ratio;
  Mat4 d{};
  if (m.plane_state == model::PlaneState::plane_strain) {
    const double lambda = e * nu / ((1 + nu) * (1 - 2 * nu)), mu = e / (2 * (1 + nu));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        d[i][j] = lambda; // Eq. D = lambda 1 1^T + 2 mu I
      d[i][i] += 2 * mu;
    }
    d[3][3] = mu;
  } else {
    const double f = e / (1 - nu * nu); // Eq. plane stress: sigma_zz = 0
    d[0][0] = d[1][1] = f;
    d[0][1] = d[1][0] = f * nu;
    d[3][3] = f * (1 - nu) / 2;
  }
  return d;
}

} // namespace

void FemProblem::Impl::setup_scene() {
  if (input.given_mesh) {
    disc.mesh = input.given_mesh->mesh;
    disc.constraints = input.given_mesh->constraints;
    disc.f_node = input.given_mesh->f_ext;
  } else {
    disc.mesh = cases::build_mesh(input.spec);
    disc.constraints = cases::build_constraints(input.spec, disc.mesh);
    cases::check_rigid_modes(input.spec, disc.mesh, disc.constraints);
    disc.f_node = cases::build_load_vector(input.spec, disc.mesh);
    disc.reaction_groups = cases::reaction_groups(input.spec, disc.mesh);
  }
  mat.region_d.clear();
  for (const model::Material& m : cases::region_materials(input.spec))
    mat.region_d.push_back(elasticity_of(m));
  mat.elastic_d = mat.region_d[0];
}

void FemProblem::Impl::make_triangulation(dealii::Triangulation<2>& tria) const {
  std::vector<dealii::Point<2>> vertices;
  vertices.reserve(disc.mesh.points.size());
  for (const mesh::Point& q : disc.mesh.points)
    vertices.emplace_back(q.x, q.y);
  std::vector<dealii::CellData<2>> cell_data(disc.mesh.triangles.size(), dealii::CellData<2>(3));
  for (std::size_t t = 0; t < disc.mesh.triangles.size(); ++t)
    for (int v = 0; v < 3; ++v)
      cell_data[t].vertices[v] = disc.mesh.triangles[t][v];
  tria.clear();
  tria.create_triangulation(vertices, cell_data, dealii::SubCellData());
  if (tria.n_active_cells() != disc.mesh.triangles.size() ||
      tria.n_vertices() != disc.mesh.points.size())
    throw std::logic_error("deal.II triangulation does not match the mesh");
}

void fill_strain_operator(const dealii::FEValues<2>& fe_values, const dealii::FESystem<2>& fe,
                          double thickness, CellData& c) {
  c.area = fe_values.JxW(0);
  c.weight = c.area * thickness;
  for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i) {
    const unsigned int comp = fe.system_to_component_index(i).first;
    const dealii::Tensor<1, 2> g = fe_values.shape_grad_component(i, 0, comp);
    // Eq. eps_xx = du_x/dx, eps_yy = du_y/dy, gamma_xy = du_x/dy + du_y/dx
    c.b[0][i] = comp == 0 ? g[0] : 0.0;
    c.b[1][i] = comp == 1 ? g[1] : 0.0;
    c.b[2][i] = comp == 0 ? g[1] : g[0];
  }
}

void FemProblem::Impl::setup_system() {
  if (input.distributed) {
    mpi::collectively([&] { setup_scene(); });
    setup_distributed();
    return;
  }
  setup_scene();
  mat.cell_d.resize(disc.mesh.triangles.size());
  for (std::size_t t = 0; t < disc.mesh.triangles.size(); ++t)
    mat.cell_d[t] = mat.region_d.at(disc.mesh.region.empty() ? 0 : disc.mesh.region[t]);
  make_triangulation(disc.triangulation);
  if (input.spec.fem.degree > 1) {
    if (input.given_mesh)
      throw std::invalid_argument("FemProblem: a MeshWithLoads has P1 nodal loads; fem.degree " +
                                  std::to_string(input.spec.fem.degree) +
                                  " needs the case's loads");
    // Degree 3 on our own element: deal.II 9.4.1's FE_SimplexP<2>(3) dies in its constructor
    // (measured: a segmentation fault in BarycentricPolynomial::value).
    if (input.spec.fem.degree == 3 || input.prefer_own) {
      setup_lagrange();
      return;
    }
    disc.fe_high = std::make_unique<dealii::FESystem<2>>(
        dealii::FE_SimplexP<2>(static_cast<unsigned int>(input.spec.fem.degree)), 2);
  }
  disc.dof_handler.reinit(disc.triangulation);
  disc.dof_handler.distribute_dofs(disc.element());
  disc.node_dof.assign(2 * disc.mesh.points.size(), dealii::numbers::invalid_dof_index);
  dealii::DynamicSparsityPattern dsp(disc.dof_handler.n_dofs());
  dealii::DoFTools::make_sparsity_pattern(disc.dof_handler, dsp);
  sys.sparsity.copy_from(dsp);
  sys.matrix.reinit(sys.sparsity);
  sys.solution.reinit(disc.dof_handler.n_dofs());
  sys.rhs.reinit(disc.dof_handler.n_dofs());
  sys.f_ext.reinit(disc.dof_handler.n_dofs());
  if (disc.fe_high)
    setup_high_order();
  else
    setup_p1();
  describe_setup(static_cast<long>(disc.dof_handler.n_dofs()));
}

void FemProblem::Impl::setup_p1() {
  // The strain operator of each cell from FEValues (one quadrature point: P1 strain is uniform).
  dealii::FEValues<2> fe_values(disc.mapping, disc.fe, disc.quadrature,
                                dealii::update_gradients | dealii::update_JxW_values);
  std::vector<global_dof_index> local(disc.fe.n_dofs_per_cell());
  disc.cells.assign(disc.triangulation.n_active_cells(), CellData{});
  for (const auto& cell : disc.dof_handler.active_cell_iterators()) {
    fe_values.reinit(cell);
    cell->get_dof_indices(local);
    CellData& c = disc.cells[cell->active_cell_index()];
    // Cell k is triangle k of the mesh, vertex for vertex (checked, not assumed).
    const auto& tri = disc.mesh.triangles[cell->active_cell_index()];
    for (unsigned int v = 0; v < 3; ++v)
      if (std::find(tri.begin(), tri.end(), static_cast<int>(cell->vertex_index(v))) == tri.end())
        throw std::logic_error("deal.II cell " + std::to_string(cell->active_cell_index()) +
                               " is not the mesh's triangle of the same index");
    fill_strain_operator(fe_values, disc.fe, input.spec.geometry.thickness, c);
    for (unsigned int i = 0; i < disc.fe.n_dofs_per_cell(); ++i) {
      const auto [comp, vertex] = disc.fe.system_to_component_index(i);
      disc.node_dof[2 * cell->vertex_index(vertex) + comp] = local[i];
      c.dofs[i] = local[i];
    }
  }
  for (std::size_t i = 0; i < disc.mesh.points.size(); ++i)
    for (int comp = 0; comp < 2; ++comp)
      sys.f_ext[disc.node_dof[2 * i + comp]] = disc.f_node[2 * i + comp];
  prescribe_particles(disc.dof_handler.n_dofs());
}

void FemProblem::Impl::describe_setup(long n_dofs) {
  // auto: UMFPACK for failure runs (the tangent may be unsymmetric or nearly singular) and for
  // small elastic ones; CG + AMG for large elastic ones (measured: faster from ~1e4 dofs, and
  // 2.6x at 5e5 dofs, with a third of the memory).
  using model::LinearSolver;
  const LinearSolver ls = input.spec.fem.linear_solver;
  const bool failure = failure_law_of(input.spec) != model::FailureLaw::none;
  sys.solver = ls != LinearSolver::automatic                         ? ls
               : failure || n_dofs <= input.spec.fem.direct_max_dofs ? LinearSolver::direct
                                                                     : LinearSolver::cg_amg;
  if (sys.solver == LinearSolver::cg_amg &&
      failure_law_of(input.spec) == model::FailureLaw::mohr_coulomb &&
      input.spec.material.flow_rule != model::FlowRule::associated)
    throw cases::CaseError(input.spec.file, "fem.linear_solver", "cg-amg",
                           "non-associated flow gives an unsymmetric tangent, which CG cannot "
                           "solve (valid here: auto, direct)");
  if (sys.solver == LinearSolver::cg_amg &&
      !input.distributed) { // MPI for Trilinos, timed apart from solves
    const auto t0 = std::chrono::steady_clock::now();
    mpi::ensure_initialized();
    out.summary.set("mpi_init_seconds", seconds_since(t0));
  }

  const mesh::MeshQuality q = mesh::quality(disc.mesh);
  out.summary.set("case", input.spec.name);
  out.summary.set("variant", input.variant_id);
  out.summary.set("solver_code", std::string("fem-dealii"));
  cases::set_scene_summary(out.summary, input.spec, disc.mesh, q,
                           input.given_mesh ? std::string("given")
                                            : cases::distribution_name(input.spec));
  out.summary.set("n_dofs", n_dofs);
  const std::string k = std::to_string(input.spec.fem.degree),
                    nq = std::to_string(input.spec.fem.degree + 1);
  out.summary.set("element",
                  disc.own       ? "Lagrange P" + k + "^2 (lagrange_triangle.h), Dunavant degree 6"
                  : disc.fe_high ? "FE_SimplexP<2>(" + k + ")^2, QGaussSimplex<2>(" + nq + ")"
                                 : std::string("FE_SimplexP<2>(1)^2, QGaussSimplex<2>(1)"));
  out.summary.set("linear_solver", std::string(model::name_of(sys.solver)));
  // Under mpirun only: the serial runs' baselines have no such quantity (absent means 1).
  if (input.distributed || mpi::launched())
    out.summary.set("n_ranks", static_cast<long>(mpi::n_ranks()));
  out.summary.set(
      "triangulation",
      std::string(input.distributed ? "parallel::fullydistributed (METIS partition)" : "serial"));
  out.summary.set("deal_ii_version", std::string(DEAL_II_PACKAGE_VERSION));
}

} // namespace psm::reference_fem
