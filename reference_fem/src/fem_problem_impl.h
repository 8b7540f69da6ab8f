#pragma once
// Private to psm_fem: the state of a FemProblem, shared by fem_problem.cpp (set-up, elasticity,
// output), fem_plasticity.cpp (Mohr-Coulomb, Newton), fem_sla.cpp (Rankine, sequentially
// linear analysis) and fem_distributed.cpp (elasticity on MPI ranks, whose state stays there).
#include "common/cases/results.h"
#include "reference_fem/src/fem_problem.h"
#include "reference_fem/src/lagrange_triangle.h"
#include "reference_fem/src/mohr_coulomb.h"

#include <array>
#include <chrono>
#include <functional>
#include <map>
#include <optional>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_simplex_p.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_fe.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

namespace dealii {
template <int dim, int spacedim> class FEValues;
namespace TrilinosWrappers {
class PreconditionAMG;
class SparseMatrix;
} // namespace TrilinosWrappers
} // namespace dealii

namespace psm::norms {
class DiscreteSolution;
}
namespace psm::cases {
class SpatialValue;
}

namespace psm::reference_fem {

/// One triangle: its six dofs (x, y of each vertex), the strain operator of its single
/// quadrature point (P1: constant strain) and its weight A t.
struct CellData {
  std::array<dealii::types::global_dof_index, 6> dofs{};
  std::array<std::array<double, 6>, 3> b{}; ///< rows: eps_xx, eps_yy, gamma_xy
  double weight = 0.0;                      ///< area * thickness [m^3]
  double area = 0.0;
};

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Timings {
  double assemble = 0.0, solve = 0.0;
  long solves = 0;
};

/// The distributed triangulation, dofs and Trilinos system of a run on MPI ranks
/// (fem_distributed.cpp).
struct Distributed;
struct DistributedDeleter {
  void operator()(Distributed* d) const;
};

/// What the run was given: the case, where the results go, the options of the FemProblem.
struct RunInput {
  cases::CaseSpec spec;
  std::string out_dir, variant_id;
  std::optional<MeshWithLoads> given_mesh; ///< instead of the case's scene (tests)
  bool distributed = false;                ///< on the ranks of MPI_COMM_WORLD (elasticity only)
  bool verbose = false;                    ///< Newton iterations on stderr (set_verbose)
  bool prefer_own = false;                 ///< FemProblem::use_own_element
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now(); ///< run()
};

/// The mesh with its constraints and loads, the triangulation, the element and the dofs: what
/// setup_system builds and every later stage reads.
struct Discretization {
  mesh::Mesh mesh;
  model::Constraints constraints;
  std::vector<double> f_node; ///< nodal loads [N], node order
  /// The constrained selectors' node-order dofs: the curve's reactions (empty: a given mesh).
  std::vector<cases::ReactionGroup> reaction_groups;
  dealii::Triangulation<2> triangulation;
  dealii::FESystem<2> fe{dealii::FE_SimplexP<2>(1), 2};
  /// fem.degree 2 or 3: FE_SimplexP<2>(degree)^2 (fem_elastic_high.cpp); null for degree 1.
  std::unique_ptr<dealii::FESystem<2>> fe_high;
  const dealii::FESystem<2>& element() const { return fe_high ? *fe_high : fe; }
  /// fem.degree 3, and 2 after FemProblem::use_own_element(): our own Lagrange triangle
  /// (lagrange_triangle.h) with its numbering, dof 2 node + component (fem_elastic_lagrange.cpp);
  /// the dof_handler has no dofs then.
  std::optional<lagrange::LagrangeTriangle> own;
  lagrange::Numbering own_nodes;
  dealii::MappingFE<2> mapping{dealii::FE_SimplexP<2>(1)};
  dealii::QGaussSimplex<2> quadrature{1};
  dealii::DoFHandler<2> dof_handler;
  std::vector<dealii::types::global_dof_index> node_dof; ///< 2 node + c -> dof
  std::vector<CellData> cells;
  std::map<dealii::types::global_dof_index, double> prescribed; ///< dof -> value at t = 0
  std::map<dealii::types::global_dof_index, double> velocity;   ///< dof -> v [m/s]
  /// Degree > 1: the reaction group (index into reaction_groups) of each dof that a condition
  /// prescribes, the particles' and the edge support points' (the first condition's), else -1.
  std::vector<int> dof_group;
};

/// The serial linear system K x = b, its loads and its solver (assemble_system, solve).
struct LinearSystem {
  dealii::SparsityPattern sparsity;
  dealii::SparseMatrix<double> matrix;
  dealii::Vector<double> solution, rhs;
  dealii::Vector<double> f_ext;                             ///< the loads in dof order
  model::LinearSolver solver = model::LinearSolver::direct; ///< fem.linear_solver resolved
  Timings timings;
};

/// The elasticity of the materials; the failure runs keep their history (plastic strains,
/// cracks) in their own files (fem_plasticity.cpp, fem_sla.cpp).
struct Materials {
  Mat4 elastic_d{};           ///< plane strain or plane stress; row zz gives sigma_zz (matrix)
  std::vector<Mat4> region_d; ///< D of each region (0: the matrix, k + 1: inclusion k)
  std::vector<Mat4> cell_d;   ///< serial: D of each cell's material (inclusions: elastic only)
};

/// What the run reports: the summary, the curve and the fields written by output_results.
struct Outputs {
  io::Summary summary;
  std::vector<double> u_node;
  std::vector<io::CurvePoint> curve;
  std::vector<double> cell_state; ///< per cell: 0 elastic, 1 plastic / cracked (VTU)
  std::vector<Vec4> cell_stress;  ///< per cell [Pa]
  /// A distributed run, on rank 0: the rank that owned each triangle (mesh.vtu's `rank`).
  std::vector<double> cell_rank;
  /// Internal forces at the solution in node order (2 per node): elastic runs (rank 0 of a
  /// distributed one) and, from cell_stress, serial P1 failure runs; empty otherwise.
  std::vector<double> f_int_node;
  /// Degree > 1: the reaction of each group, sum of K u - f over its dofs (record_reactions).
  std::vector<double> high_order_reactions;
};

struct FemProblem::Impl {
  RunInput input;
  Discretization disc;
  LinearSystem sys;
  Materials mat;
  Outputs out;
  std::unique_ptr<Distributed, DistributedDeleter> dist; ///< a distributed run's own state

  void setup_system();
  /// The mesh, constraints, loads and materials (on every rank of a distributed run).
  void setup_scene();
  /// The triangulation of exactly the mesh's triangles: vertex i is mesh point i, cell k is
  /// triangle k.
  void make_triangulation(dealii::Triangulation<2>& tria) const;
  /// The linear solver (fem.linear_solver resolved for n_dofs) and the set-up's summary keys.
  void describe_setup(long n_dofs);
  /// fem.degree 1: each cell's strain operator, the nodal loads and the prescribed values.
  void setup_p1();
  /// K = sum B^T D_c B w and f_int = sum B^T sigma_c w with each cell's tangent and stress.
  void assemble_system(const std::vector<Mat4>& tangents, const std::vector<Vec4>& stresses);
  /// Solves sys.matrix x = sys.rhs with x = values on the constrained dofs (modifies
  /// the matrix and right-hand side); direct or CG + AMG.
  void solve(const std::map<dealii::types::global_dof_index, double>& values,
             dealii::Vector<double>& x);
  void output_results();

  void run_elastic();
  /// fem.degree 2 or 3: the dof maps, the loads integrated with the element's shape functions
  /// and the prescribed values at every boundary support point (set-up), then the solve.
  void setup_high_order();
  void run_elastic_high_order();
  /// The error norms (exact.h) of the degree 2 or 3 field.
  std::vector<std::pair<std::string, double>> high_order_norms() const;
  /// Our own element (fem.degree 3, or 2 with use_own_element): the numbering, the loads, the
  /// prescribed values at the boundary edges' nodes, then K, the solve and the norms.
  void setup_lagrange();
  void run_elastic_lagrange();
  std::vector<std::pair<std::string, double>> lagrange_norms() const;
  /// Any degree: the particles' prescribed values and velocities (constraints), and dof_group
  /// (n_dofs entries) from reaction_groups.
  void prescribe_particles(std::size_t n_dofs);
  /// Degree > 1: dof d (component comp) of an edge support point at x, y under condition
  /// `condition` (ux, uy: its values), unless a condition before it prescribes d.
  void prescribe_edge_dof(std::size_t condition, dealii::types::global_dof_index d, int comp,
                          double x, double y, const cases::SpatialValue& ux,
                          const cases::SpatialValue& uy);
  /// Degree > 1: `body(b, selected, ux, uy)` for each boundary condition b in order, with the
  /// particles it selects (selected[node] != 0) and its ux, uy (values or expressions).
  void for_each_condition(const std::function<void(std::size_t b, const std::vector<char>& selected,
                                                   const cases::SpatialValue& ux,
                                                   const cases::SpatialValue& uy)>& body) const;
  /// The index in reaction_groups of the group of condition `condition`'s component, -1 for none.
  int reaction_group_of(std::size_t condition, int component) const;
  /// After a degree > 1 solve with the stiffness before the boundary values: the residual, the
  /// reactions (dof_group), the centroid stresses, u_node, the apparent moduli and the probes.
  void finish_high_order(const dealii::SparseMatrix<double>& stiffness,
                         const std::map<dealii::types::global_dof_index, double>& values,
                         const norms::DiscreteSolution& field);
  /// Mohr-Coulomb: increments, Newton, line search, cutbacks (fem_plasticity.cpp).
  class MohrCoulombRun;
  void run_mohr_coulomb();
  /// Rankine: the sequentially linear analysis (fem_sla.cpp).
  class RankineSlaRun;
  void run_rankine_sla();

  // distributed (fem_distributed.cpp): set-up and the elastic run (rank 0 gathers the field)
  void setup_distributed();
  void run_elastic_distributed();

  // helpers
  Vec4 cell_strain(const CellData& c, const dealii::Vector<double>& u) const;
  /// Internal forces of the cell stresses (f = sum B^T sigma w), into `f`.
  void internal_forces(const std::vector<Vec4>& stresses, dealii::Vector<double>& f) const;
  /// Prescribed values at time t.
  std::map<dealii::types::global_dof_index, double> prescribed_at(double t) const;
  /// The curve side's nodal entries 2 node + component (outputs.curve), empty for none.
  std::vector<int> curve_nodes() const;
  /// The curve side's dofs, empty for none.
  std::vector<dealii::types::global_dof_index> curve_dofs() const;
  /// -1 where the curve side is pulled or pushed in the negative direction (its prescribed
  /// velocities sum below 0), else 1: the curve is positive in the loading direction.
  double curve_sign() const;
  /// broken: the triangles cracked (Rankine) or plastic (Mohr-Coulomb) at this point.
  io::CurvePoint curve_point(long step, double time, const dealii::Vector<double>& u,
                             const dealii::Vector<double>& f_int, long broken = 0) const;
  /// The same from vectors in node order (2 per node), elastic (broken = 0).
  io::CurvePoint curve_point_nodal(long step, double time, const std::vector<double>& u,
                                   const std::vector<double>& f_int) const;
  /// Appends p to the curve and raises `peak` to its |force|; true when the force has dropped
  /// below loading.stop_after_drop times the peak (the incremental runs stop there).
  bool add_curve_point(io::CurvePoint p, double& peak);
  void record_peak();
  /// The reactions of the supports (cases::reaction_quantities) into the summary, where the
  /// internal forces are known (P1).
  void record_reactions();
  /// Per triangle stresses (cell_stress, or the CST of u_node where this rank has no cells)
  /// and their area-weighted means at the nodes (docs/results.md).
  std::vector<cases::StressState> triangle_stresses() const;
  void nodal_from(const dealii::Vector<double>& u);
  /// After the elastic solve, from u_node and the internal forces in node order (2 per node):
  /// the residual, the curve point, the peak and the apparent moduli.
  void finish_elastic(const std::vector<double>& f_int);
  /// The quantities measured on the nodal field u_node: the apparent moduli (Eq. 34) and the
  /// probes (elastic runs at every degree).
  void record_field_measures();
  /// mesh.vtu through cases::write_results_vtu, the particle-spring solver's fields and names:
  /// the nodal displacements, `failed` (cell_state), `rank` (distributed), the stresses.
  void write_vtu(const std::vector<cases::StressState>& triangle,
                 const std::vector<cases::StressState>& particle) const;
  void write_files(); ///< params.yaml, field.csv, triangles.csv, mesh.vtu, curve.csv, summary
};

/// The strain operator and weight of a cell from its FEValues (P1: one quadrature point).
void fill_strain_operator(const dealii::FEValues<2, 2>& fe_values, const dealii::FESystem<2>& fe,
                          double thickness, CellData& c);
/// The strain of a cell (Voigt, eps_zz = 0) from the dof values u (any vector with operator()).
template <class VectorType> Vec4 strain_of(const CellData& c, const VectorType& u) {
  Vec4 e{};
  for (int i = 0; i < 6; ++i) {
    const double ui = u(c.dofs[i]);
    e[0] += c.b[0][i] * ui; // Eq. eps = B u
    e[1] += c.b[1][i] * ui;
    e[3] += c.b[2][i] * ui;
  }
  return e;
}
/// K_e = B^T D B w of a cell.
void element_stiffness(const CellData& c, const Mat4& d, dealii::FullMatrix<double>& k);
/// f_e = B^T sigma w of a cell, added to f (any vector type with operator()).
template <class VectorType>
void add_element_forces(const CellData& c, const Vec4& s, VectorType& f) {
  for (int i = 0; i < 6; ++i) // Eq. f_int = B^T sigma A t
    f(c.dofs[i]) += (c.b[0][i] * s[0] + c.b[1][i] * s[1] + c.b[2][i] * s[3]) * c.weight;
}
/// Trilinos ML smoothed aggregation for elasticity, the rigid translations as constant modes
/// (modes[c][d]: dof d is of component c), or those of a DoFHandler.
void initialize_amg(dealii::TrilinosWrappers::PreconditionAMG& amg,
                    const dealii::TrilinosWrappers::SparseMatrix& k,
                    const std::vector<std::vector<bool>>& modes);
void initialize_amg(dealii::TrilinosWrappers::PreconditionAMG& amg,
                    const dealii::TrilinosWrappers::SparseMatrix& k,
                    const dealii::DoFHandler<2>& dof_handler);
/// K_e += B^T D B w with b[i] the strain (e_xx, e_yy, gamma_xy) of local dof i.
void add_btdb(const std::vector<std::array<double, 3>>& b, const Mat4& d, double w,
              dealii::FullMatrix<double>& k);

/// sigma = D eps with the in-plane strain (eps_zz = 0).
Vec4 stress_of(const Mat4& d, const Vec4& eps);

} // namespace psm::reference_fem
