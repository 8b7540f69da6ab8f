#pragma once
// What both solvers report of a solved scene besides its curve (docs/results.md): the stresses
// per triangle and per particle with the same column names, the reactions of the boundary
// conditions with the same keys and sign, and the field and triangle CSV files.
#include "common/cases/case_spec.h"
#include "common/io/curve.h"
#include "common/io/summary.h"
#include "common/mesh/mesh.h"

#include <string>
#include <utility>
#include <vector>

namespace psm::cases {

/// A stress state, tension positive [Pa]: the in-plane components, the out-of-plane one of the
/// plane state and the in-plane principal stresses s1 >= s2.
struct StressState {
  double sxx = 0.0, syy = 0.0, sxy = 0.0, szz = 0.0, s1 = 0.0, s2 = 0.0;
};
/// The column names of a StressState, in this order, in field.csv and triangles.csv.
inline constexpr const char* kStressColumns = "sxx,syy,sxy,szz,s1,s2";
/// The names of the six components, for VTU fields.
const std::vector<std::string>& stress_names();

/// sigma_zz of the plane state: plane strain nu (sxx + syy) (eps_zz = 0), plane stress 0.
double out_of_plane_stress(const model::Material& m, double sxx, double syy);
/// The state of in-plane stresses and sigma_zz, with its principal values (Mohr's circle).
StressState stress_state(double sxx, double syy, double sxy, double szz);
/// The state of in-plane stresses, sigma_zz from the material's plane state.
StressState stress_state(const model::Material& m, double sxx, double syy, double sxy);

/// The CST stress sigma = D B u of every triangle (each triangle's region material), u: 2 per
/// particle. Exact for the linear element; the particle-spring solver's exact calibration.
std::vector<StressState> cst_stresses(const CaseSpec& spec, const mesh::Mesh& mesh,
                                      const std::vector<double>& u);
/// The area-weighted mean of the stresses of the triangles around each particle (the
/// particle-spring criterion's cst-average; exact for a uniform stress), all six components
/// averaged (principal values recomputed from the mean components).
std::vector<StressState> particle_average(const mesh::Mesh& mesh,
                                          const std::vector<StressState>& triangle);

/// The constrained dofs (2 node + component) whose reaction each key sums: one group per
/// constrained component of each condition (see reaction_quantities), in condition order.
struct ReactionGroup {
  std::string key; ///< reaction_<selector>_x | _y
  std::vector<int> dofs;
};
std::vector<ReactionGroup> reaction_groups(const CaseSpec& spec, const mesh::Mesh& mesh);
/// The keys of the groups, in order (the curve's reaction columns).
std::vector<std::string> reaction_keys(const std::vector<ReactionGroup>& groups);
/// sum over each group of f_int - load_factor f_ext (the loads scaled as the curve's driver
/// scales them).
std::vector<double> reactions(const std::vector<ReactionGroup>& groups,
                              const std::vector<double>& f_int, const std::vector<double>& f_ext,
                              double load_factor = 1.0);

/// Reactions of the boundary conditions, the force the supports exert on the body [N]:
/// f_int - f_ext summed over each condition's constrained components at its particles, in the
/// global axes (a dof constrained by several conditions counts for the first). Keys
/// `reaction_<selector>_x` / `_y` for each constrained component (`point-<k>` for the point
/// selector of condition k); conditions on the same selector add up. In equilibrium the
/// reactions and the applied loads sum to zero. f_int, f_ext: 2 per particle.
std::vector<std::pair<std::string, double>> reaction_quantities(const CaseSpec& spec,
                                                                const mesh::Mesh& mesh,
                                                                const std::vector<double>& f_int,
                                                                const std::vector<double>& f_ext);

/// The one point of a static run's curve (outputs.curve not none): step 1 at the time
/// loading.duration, the mean displacement of the curve side's particles and the sum of the
/// internal forces f_int on them in the side's direction (cases::curve_side). u, f_int: 2 per
/// particle.
io::CurvePoint static_curve_point(const CaseSpec& spec, const mesh::Mesh& mesh,
                                  const std::vector<double>& u, const std::vector<double>& f_int);
/// The summary keys of a curve, the same for both solvers (io::curve_stats): curve_points,
/// peak_force, displacement_at_peak, peak_stress (the peak force over the curve side's length
/// times the thickness), peak_step, elastic_stiffness, snap_back_ratio, final_force_ratio,
/// final_displacement_ratio. Empty for an empty curve.
std::vector<std::pair<std::string, io::Summary::Value>>
curve_quantities(const CaseSpec& spec, const mesh::Mesh& mesh,
                 const std::vector<io::CurvePoint>& curve);

/// field.csv: `particle,x,y,ux,uy`, the `extra` columns (name, one value per particle), then
/// `node_tag` and kStressColumns of the particle stresses (new columns go at the end: readers
/// by position keep working). node_tag: the input mesh's node tag (a Gmsh file's) or the
/// generated particle's index before renumbering.
struct Column {
  std::string name;
  std::vector<double> values;
};
void write_field_csv(const std::string& path, const mesh::Mesh& mesh, const std::vector<double>& u,
                     const std::vector<StressState>& particle,
                     const std::vector<Column>& extra = {});
/// triangles.csv: `triangle,a,b,c,region,x,y,` (nodes, region, centroid) then kStressColumns.
void write_triangles_csv(const std::string& path, const mesh::Mesh& mesh,
                         const std::vector<StressState>& triangle);
/// The six components of each state as scalar fields named `prefix` + stress_names() (VTU).
std::vector<Column> stress_fields(const std::vector<StressState>& s, const std::string& prefix);

} // namespace psm::cases
