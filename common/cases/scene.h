#pragma once
// From a case to what both solvers discretise: the mesh, the particles each boundary condition
// and load acts on, and the check that the conditions leave no rigid-body mode.
#include "common/cases/case_spec.h"
#include "common/mesh/mesh.h"
#include "common/model/boundary.h"

#include <string>
#include <utility>
#include <vector>

namespace psm::cases {

/// The domain of a rectangle or dog-bone geometry (not for gmsh).
mesh::Domain build_domain(const Geometry& g);

/// The mesh of a case: generated from the particle distribution, or read from the Gmsh file;
/// triangle t is in material region k + 1 when its centroid is inside inclusion k, else 0 (a
/// Gmsh file's physical tags are not materials: they are replaced). Throws CaseError for an
/// inclusion that holds no triangle.
mesh::Mesh build_mesh(const CaseSpec& spec);
/// The same with the regions as generated or read (0, or a Gmsh file's physical tags).
mesh::Mesh build_mesh_geometry(const CaseSpec& spec);

/// The checks of a case's scene that need the geometry (made when the case is loaded): the
/// domain of a domain, disc, rectangle or dog-bone is valid, and every selector names a
/// built-in selector or a curve or loop of it (Gmsh names are checked when the file is read).
void check_scene(const CaseSpec& spec);

/// An edge group per name of the domain (each curve name and loop name): the boundary edges
/// whose both ends lie on its curves. Selectors by name use them.
void attach_curve_groups(const mesh::Domain& domain, mesh::Mesh& mesh);

mesh::BoundingBox bounding_box(const mesh::Mesh& mesh);
int nearest_node(const mesh::Mesh& mesh, double x, double y);

/// Nodes a selector picks, sorted. Throws CaseError (key `key`) when it picks none.
std::vector<int> select_nodes(const mesh::Mesh& mesh, const Selector& s, const std::string& file,
                              const std::string& key);
/// Boundary edges whose both nodes the selector picks (for tractions).
std::vector<mesh::BoundaryEdge> select_edges(const mesh::Mesh& mesh, const Selector& s,
                                             const std::string& file, const std::string& key);

/// The side a force-displacement curve is measured on (outputs.curve; model::CurveSide): its
/// particles, the curve's displacement component and the side's length. Empty for none.
model::CurveSide curve_side(const CaseSpec& spec, const mesh::Mesh& mesh);

/// The constrained degrees of freedom of the boundary conditions, with their prescribed values.
model::Constraints build_constraints(const CaseSpec& spec, const mesh::Mesh& mesh);

/// Throws CaseError (key `boundary_conditions`) when the constraints leave a rigid-body mode
/// (translation in x, in y, or the rotation) free: checked by the rank of the three rigid modes
/// restricted to the constrained degrees of freedom.
void check_rigid_modes(const CaseSpec& spec, const mesh::Mesh& mesh, const model::Constraints& c);

/// Connected pieces (particles joined through triangles): piece[i] for each particle.
std::vector<int> connected_pieces(const mesh::Mesh& mesh, int& n_pieces);

/// Consistent nodal forces of the loads, 2 per node, interleaved x, y [N]: a uniform traction
/// or pressure on each selected boundary edge (the mesh's edges, chords of an arc) t L / 2 to
/// each end; a force on the particle nearest to its point (within the mean edge length);
/// a body force b A t / 3 to each node of each triangle.
std::vector<double> build_load_vector(const CaseSpec& spec, const mesh::Mesh& mesh);

/// The loads as point samples, for an element of any order: each a point of triangle `triangle`
/// (on its edge for a traction or pressure) and the force it carries [N] (the load's density
/// times the quadrature weight, the length or area, and the thickness); a point force is one
/// sample at its particle. The consistent nodal forces of an element are sum f N_i(x, y) over
/// the samples; with N_i the P1 hat functions they are build_load_vector's (test). Tractions:
/// `line_points` Gauss-Legendre points per edge; body forces: triangle_rule(triangle_degree).
std::vector<model::LoadSample> load_samples(const CaseSpec& spec, const mesh::Mesh& mesh,
                                            int line_points, int triangle_degree);

/// Summary quantities of the scene, the same for both solvers: `spacing` (generated meshes) or
/// `mean_edge_length` (a Gmsh mesh, which has no spacing), and `point_load_distance` (the
/// largest distance between a force's point and its particle) where there are forces.
std::vector<std::pair<std::string, double>> scene_quantities(const CaseSpec& spec,
                                                             const mesh::Mesh& mesh);
/// The probes (outputs.probes) of the displacement u (2 per particle): name -> mean value.
std::vector<std::pair<std::string, double>>
probe_quantities(const CaseSpec& spec, const mesh::Mesh& mesh, const std::vector<double>& u);

/// Memory: the estimated particle count of a generated mesh (area / (0.8 h^2) + perimeter / h,
/// above every distribution's count), the bytes of a run of n particles, and the check against
/// solver.memory_limit (default: half the physical memory). Throws CaseError naming the key,
/// the estimate and the limit.
double estimated_particles(const mesh::Domain& domain, double spacing);
double estimated_bytes(double n_particles);
double memory_limit(const CaseSpec& spec);
void check_memory(const CaseSpec& spec, double n_particles);

} // namespace psm::cases
