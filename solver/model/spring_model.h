#pragma once
// The particle-spring system of a whole mesh: nine springs per triangle, lumped masses (Eq. 7),
// and the internal-force operator f = dPi/du that the integrators and solvers use.
#include "common/mesh/mesh.h"
#include "common/model/material.h"
#include "solver/model/calibration.h"
#include "solver/model/cst_kernel.h"

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Sparse>

namespace psm::solver {

/// What a time integrator needs of a mechanical system (MFEM style: the integrator does not
/// know what it integrates). Degrees of freedom are interleaved (x, y) per particle.
class ForceOperator {
public:
  virtual ~ForceOperator() = default;
  virtual int n_dofs() const = 0;
  /// f = dPi/du (the negative of the internal restoring force), overwritten: by default the team
  /// call in a parallel region of its own.
  virtual void internal_forces(const double* u, double* f) const;
  /// f = dPi/du, overwritten, work-shared over the calling OpenMP team (orphaned `omp for`):
  /// called by every thread of a parallel region, or outside one (then serial); ends in a
  /// barrier. Lets an integrator fuse its update and the force evaluation in one region.
  virtual void internal_forces_team(const double* u, double* f) const = 0;
  /// Is the system large enough for a thread team to pay off?
  virtual bool use_threads() const = 0;
  /// 1/2 u . f(u) by default (a linear operator's strain energy).
  virtual double strain_energy(const double* u) const;
  virtual const std::vector<double>& lumped_mass() const = 0; ///< per dof [kg]

  /// Optional split form of internal_forces_team, for an integrator that sums each particle's
  /// forces inside its own update loop (a pass over f and a barrier less a step): after
  /// corner_forces_team(u), f at particle i is the sum, in slot order, of the slots
  /// node_begin[i] ... node_begin[i + 1] - 1 of force (fx, fy each), starting from 0.
  /// padded: every particle has at least kGatherSlots slots, the unused ones +0.0.
  struct CornerForces {
    const int* node_begin = nullptr;
    const double* force = nullptr;
    bool padded = false;
  };
  /// Offered by this operator? (Otherwise corner_forces_team must not be called.)
  virtual bool has_corner_forces() const { return false; }
  virtual CornerForces corner_forces() const { return {}; }
  /// Team call like internal_forces_team; fills the slots for u.
  virtual void corner_forces_team(const double* /*u*/) const {}
};

/// Force at particle i from the corner-force slots: the one summation order of the gather.
inline void gather_corner_forces(const ForceOperator::CornerForces& c, int i, double& fx,
                                 double& fy) {
  fx = 0.0, fy = 0.0;
  for (int k = c.node_begin[i]; k < c.node_begin[i + 1]; ++k)
    fx += c.force[2 * k], fy += c.force[2 * k + 1];
}

/// The slots each particle has at the least in a padded corner buffer (SpringModel's gather).
inline constexpr int kGatherSlots = 8;

/// gather_corner_forces on a padded buffer (c.padded): kGatherSlots slots in a loop of fixed
/// count, then the rest. The same bits: the unused slots hold +0.0, and adding +0.0 changes
/// no sum that starts from +0.0 (in round-to-nearest such a sum is never -0.0). A loop whose
/// exit the branch predictor need not guess; the exit of the particle's own count cost the
/// fused update up to 2.3x with code layout (docs/spring-model.md, "Code layout").
inline void gather_padded_corner_forces(const ForceOperator::CornerForces& c, int i, double& fx,
                                        double& fy) {
  const int begin = c.node_begin[i], end = c.node_begin[i + 1];
  cst::Pair sum = {0.0, 0.0}; // (fx, fy): each lane the scalar sum
  for (int k = begin; k < begin + kGatherSlots; ++k) {
    cst::Pair slot;
    std::memcpy(&slot, c.force + 2 * static_cast<size_t>(k), sizeof(cst::Pair));
    sum += slot;
  }
  fx = sum[0], fy = sum[1];
  for (int k = begin + kGatherSlots; k < end; ++k) // a particle of more than kGatherSlots corners
    fx += c.force[2 * k], fy += c.force[2 * k + 1];
}

enum class ForceKernel {
  automatic, ///< cst where the calibration equals the CST (exact), element otherwise
  element,   ///< the triangle's 6x6 stiffness assembled once from its nine springs
  springs,   ///< the nine springs evaluated one by one (docs/spring-model.md gradient)
  cst        ///< exact calibration only: its stiffness in factored form t A B^T D B
};
struct ForceKernelInfo {
  ForceKernel id;
  std::string_view name;
  std::string_view help;
};
const std::vector<ForceKernelInfo>& force_kernel_registry();
std::vector<std::string> force_kernel_names();
ForceKernel parse_force_kernel(const std::string& name); ///< throws std::invalid_argument
std::string_view name_of(ForceKernel k);

/// Which stiffness the triangles carry: a calibration, or the CST itself (the FEM oracle).
struct StiffnessSource {
  bool cst_oracle = false;
  Calibration calibration = Calibration::exact;
};

/// Below this many triangles (or dofs) the loops run on one thread: the fork and the barriers
/// cost more than they save. The schedule, and so the bits, are the same either way.
inline constexpr int kParallelThreshold = 4096;

/// From this many triangles the automatic schedule is scatter, below it gather: measured idle
/// (docs/spring-model.md, "Parallel forces"), scatter was faster at 1e5 and 1e6 triangles on one
/// and two threads, gather at 1e4 on two. The bits are the same either way.
inline constexpr int kScatterThreshold = 50000;

/// How the force pass avoids two threads adding into one particle. Each sums each particle's
/// forces in an order fixed by the mesh alone, so the bits never depend on the thread count; gather
/// and scatter form the same sums in the same order (increasing triangle), so they agree bit for
/// bit.
enum class ForceSchedule {
  automatic, ///< scatter from kScatterThreshold triangles, gather below (both measured faster
             ///< than colours from 1e4 to 1e6 triangles: docs/spring-model.md)
  colours,   ///< chunks of triangles coloured conflict-free; one barrier per colour (5-6)
  gather,    ///< triangles write their corner forces to a buffer, then each particle sums its
             ///< corners: two balanced passes, two barriers, 48 B a triangle more traffic
  scatter    ///< each thread's contiguous range of triangles adds its corner forces straight into
             ///< f (a particle's first corner replaces the stale value); only the "seam"
             ///< particles that two ranges share go through slots, summed in the gather's order
             ///< by the last range's thread once the ranges before it are done. No corner
             ///< buffer; the unfused step (one force pass, one update pass)
};

class SpringModel : public ForceOperator {
public:
  SpringModel(const mesh::Mesh& mesh, const model::Material& material, double thickness,
              StiffnessSource source, ForceKernel kernel = ForceKernel::element,
              ForceSchedule schedule = ForceSchedule::automatic);
  /// One material per mesh region (triangle t takes region_materials[mesh.region[t]]). The cst
  /// kernel needs one Poisson's ratio and plane state for all (it scales t A by E_r / E_0).
  /// Throws std::invalid_argument for a region without a material.
  SpringModel(const mesh::Mesh& mesh, const std::vector<model::Material>& region_materials,
              double thickness, StiffnessSource source, ForceKernel kernel = ForceKernel::element,
              ForceSchedule schedule = ForceSchedule::automatic);

  int n_dofs() const override { return 2 * n_nodes_; }
  int n_nodes() const { return n_nodes_; }
  int n_triangles() const { return static_cast<int>(triangles_.size()); }
  void internal_forces_team(const double* u, double* f) const override;
  bool use_threads() const override { return n_triangles() >= kParallelThreshold; }
  bool has_corner_forces() const override { return schedule_ == ForceSchedule::gather; }
  CornerForces corner_forces() const override {
    return {node_corner_begin_.data(), corner_force_.data(), true};
  }
  void corner_forces_team(const double* u) const override;
  const std::vector<double>& lumped_mass() const override { return mass_; }

  /// What replaces the kernel on the triangles taken out of the fast path (deactivate_triangle):
  /// the failure model's damaged triangles and the broken pairs they carry.
  class TriangleHook {
  public:
    virtual ~TriangleHook() = default;
    /// The corner forces fe (fx, fy per corner) of deactivated triangle t at u. Called once per
    /// triangle and pass, from the thread that owns t's block.
    virtual void triangle_forces(int t, const double* u, double fe[6]) const = 0;
    /// After block [t0, t1) of a pass that writes stresses: its active triangles' stresses
    /// are in stress[3t..3t+2] (and still in cache). From the thread that owns the block.
    virtual void stresses_written(int /*t0*/, int /*t1*/, const double* /*stress*/) const {}
  };
  /// The gather schedule's corner pass (team call like corner_forces_team) in which the
  /// deactivated triangles take their forces from hook, and, with the cst kernel and stress !=
  /// nullptr, every active triangle writes its stress D B u (sxx, syy, sxy of region 0's D: the
  /// kernel's own intermediate, bitwise) to stress[3t..3t+2]. Blocks of 256 triangles without a
  /// deactivated one run the plain kernel.
  void corner_forces_team(const double* u, const TriangleHook& hook, double* stress) const;
  static constexpr int kBlock = 256; ///< triangles per work item of the corner pass

  ForceKernel kernel() const { return kernel_; } ///< never automatic
  const TriangleSprings& springs(int t) const { return springs_[t]; }
  const std::array<int, 3>& triangle(int t) const { return triangles_[t]; }
  Matrix6 element_stiffness(int t) const;
  /// The cst kernel's seven numbers of triangle t: b_0..2, c_0..2 (dN/dx, dN/dy) and t A
  /// (cst_kernel.h); zeros for the other kernels.
  std::array<double, 7> cst_gradient(int t) const {
    std::array<double, 7> g{};
    if (!gradient_.empty())
      for (int k = 0; k < 7; ++k)
        g[k] = gradient_[gradient_index(t, k)];
    return g;
  }
  /// Triangles whose 6x6 stiffness has a negative eigenvalue (indefinite element).
  int n_indefinite_triangles() const { return n_indefinite_; }
  int n_colors() const { return static_cast<int>(color_chunks_.size()); }
  /// The scatter schedule's blocks of kBlock triangles, on a team of n_threads, whose first
  /// corners are masked rather than their particles zeroed before the block (the particles are
  /// not consecutive indices: another numbering than first use, or the seam); builds the plan.
  int n_masked_scatter_blocks(int n_threads) const;
  ForceSchedule schedule() const { return schedule_; } ///< never automatic

  /// Takes triangle t out of the fast elastic path (its data is zeroed: no branch is added to the
  /// kernels, so the elastic scene runs exactly as before). The failure model carries what is left
  /// of a damaged triangle in its own list.
  void deactivate_triangle(int t);
  /// The elasticity of region 0 (the matrix), the one of every triangle in a one-material model.
  const Elasticity& elasticity() const { return elasticity_; }

  /// Global stiffness K (n_dofs x n_dofs), compressed.
  Eigen::SparseMatrix<double> assemble_stiffness() const;

private:
  /// Triangle t's springs (or the CST's stiffness), its packed stiffness, its shape gradients
  /// for the cst kernel, its lumped masses (Eq. 7); counts it if indefinite.
  void add_triangle(int t, const mesh::Mesh& mesh,
                    const std::vector<model::Material>& region_materials,
                    const std::vector<Elasticity>& region_d, int region, double thickness,
                    const StiffnessSource& source);
  void build_colours(int chunk_size);
  void build_gather();
  /// The scatter schedule for a team of n_threads (its seam depends on the team size).
  struct ScatterPlan {
    int n_threads = 1;
    std::vector<int> range_begin; ///< n_threads + 1 offsets: thread k's triangles (whole blocks)
    /// Per triangle: bit c, corner c is the first (smallest t) of a particle one range owns; bit
    /// 3 + c, corner c belongs to a seam particle (its force goes to a slot). An enum, not a char
    /// type: a store to f cannot alias it, so the kernel loads it once a triangle.
    enum class Corners : std::uint8_t {};
    std::vector<Corners> code;
    /// Per block of kBlock triangles: the particles whose first corner (bit c of code) lies in
    /// it, when they are the consecutive indices zero_begin[b] ... zero_end[b] - 1 (always so
    /// with particles in the order of first use, but for the seam): the pass zeroes them before
    /// the block and adds every corner without a mask. zero_begin[b] = -1: they are not, and
    /// the block masks its first corners.
    std::vector<int> zero_begin, zero_end;
    std::vector<int> seam_corner_begin; ///< n_threads + 1 offsets into seam_slot by range
    std::vector<int> seam_slot;         ///< the slot of each seam corner, in (t, c) order
    std::vector<int> seam_particle;     ///< not owned by one range (or of no triangle), increasing
    std::vector<int> seam_begin;    ///< seam particle k's slots: seam_begin[k] ... [k + 1] - 1 by t
    std::vector<double> seam_force; ///< scratch of the force pass (fx, fy per slot)
    /// Seam particle seam_sum[j] (an index into seam_particle) is summed by thread k for
    /// seam_sum_begin[k] <= j < seam_sum_begin[k + 1]: the last range that touches it, which
    /// waits for the ranges before it only, not for a barrier of the whole team.
    std::vector<int> seam_sum_begin;
    std::vector<int> seam_sum;
    struct alignas(64) Progress {
      std::atomic<long> passes{0}; ///< force passes range k has finished (written by thread k)
    };
    std::vector<Progress> done;
  };
  /// The plans built so far, by team size; built on first use under a lock (several threads of a
  /// team may ask at once), then found through `last` without one. A copy starts empty.
  struct ScatterPlans {
    ScatterPlans() = default;
    ScatterPlans(const ScatterPlans&) {}
    ScatterPlans& operator=(const ScatterPlans&) {
      by_team_size.clear(), last = nullptr; // the plans were of the old triangles
      return *this;
    }
    std::mutex mutex;
    std::map<int, std::unique_ptr<ScatterPlan>> by_team_size;
    std::atomic<ScatterPlan*> last{nullptr};
  };
  /// The particles not all of whose triangles lie in one of the ranges, and those of none.
  std::vector<int> seam_particles(const std::vector<int>& range_begin) const;
  /// seam_sum_begin, seam_sum, done; seam_index: particle -> its index in seam_particle, or -1.
  void assign_seam_sums(ScatterPlan& plan, const std::vector<int>& seam_index) const;
  ScatterPlan build_scatter_plan(int n_threads) const;
  ScatterPlan& scatter_plan(int n_threads) const; ///< thread-safe
  void scatter_forces_team(const double* u, double* f) const;
  /// Thread k's part of the seam: marks its range done, waits for the ranges before it (if it has
  /// seam particles to sum), sums them. Without a barrier: the caller ends in one.
  void sum_seam(ScatterPlan& plan, int k, double* f) const;
  // The kernels hand each corner force to a sink: sink(t, corner, fx, fy).
  template <class Sink> void forces(int t_begin, int t_end, const double* u, Sink sink) const;
  template <class Sink>
  void forces_element(int t_begin, int t_end, const double* u, Sink sink) const;
  template <class Sink>
  void forces_springs(int t_begin, int t_end, const double* u, Sink sink) const;
  template <class Sink> void forces_cst(int t_begin, int t_end, const double* u, Sink sink) const;
  /// The cst kernel; kStress: it also writes each triangle's stress D B u (3 per triangle).
  template <class Sink, bool kStress>
  void forces_cst_stress(int t_begin, int t_end, const double* u, Sink sink, double* stress) const;

  int n_nodes_ = 0;
  ForceKernel kernel_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<TriangleSprings> springs_;
  std::vector<double> packed_; ///< upper triangle of each 6x6, 21 per triangle, row-major
  /// cst kernel: b_0..2, c_0..2 (dN/dx, dN/dy) and t A of each triangle, interleaved by pairs
  /// of triangles (2q, 2q + 1): number k of triangle t at 14 (t / 2) + 2 k + t % 2, so that the
  /// kernel on pairs loads each number of a pair as one vector (a last odd triangle pairs with
  /// zeros).
  std::vector<double> gradient_;
  static size_t gradient_index(int t, int k) {
    return 14 * (static_cast<size_t>(t) / 2) + 2 * static_cast<size_t>(k) + (t & 1);
  }
  /// 2 p for corner c of triangle t at 3 t + c, the offset of particle p's x dof in u and f,
  /// unsigned so that it indexes without a sign extension or a doubling: the cst kernel and the
  /// scatter's sums read it instead of triangles_.
  std::vector<std::uint32_t> corner_dof_;
  Elasticity elasticity_;
  int n_regions_ = 1;
  std::vector<double> mass_;
  int n_indefinite_ = 0;
  // Conflict-free schedule: chunks of consecutive triangles, coloured so that two chunks of one
  // colour share no particle. Colours run in order, the chunks of a colour in parallel, so the
  // sum at each particle is formed in the same order for any number of threads (bitwise
  // reproducible).
  ForceSchedule schedule_;
  std::vector<int> chunk_begin_; ///< n_chunks + 1 offsets
  std::vector<std::vector<int>> color_chunks_;
  // Gather schedule: corner c of triangle t writes its force (fx, fy) to slot corner_slot_[3t + c]
  // of corner_force_ (at least kGatherSlots a particle, those of no corner +0.0 for good); the
  // slots of particle i are node_corner_begin_[i] ... [i + 1] - 1, in
  // the order of increasing t, so the gather reads them contiguously.
  std::vector<int> node_corner_begin_;
  std::vector<int> corner_slot_;
  mutable std::vector<double> corner_force_; ///< scratch of the force pass (not reentrant)
  std::vector<char> inactive_;               ///< per triangle: taken out by deactivate_triangle
  std::vector<int> block_inactive_;    ///< per block of kBlock triangles: how many are inactive
  mutable ScatterPlans scatter_plans_; ///< scatter schedule (its seam scratch: not reentrant)
};

} // namespace psm::solver
