#pragma once
// The bandwidth roofline of the explicit step, measured in the same run as the step
// (psm_bench): a STREAM triad a = b + s c on arrays far larger than the caches, and the bytes a
// step of the cst kernel must move at the least, so that a step's throughput can be reported as a
// fraction of what the memory bandwidth allows on whatever machine runs it.
#include <cstddef>

namespace psm::bench {

/// STREAM's triad a[i] = b[i] + s c[i] over n doubles a pass on `threads` threads; the median
/// bandwidth of `passes` passes [bytes/s], counting 24 bytes an element (STREAM's convention:
/// the write-allocate read of a is not counted, so the figure is a lower bound of the traffic).
double triad_bandwidth(std::size_t n, int threads, int passes);

/// triad_bandwidth of 3 x 2^24 doubles (384 MB) and 7 passes, measured once per thread count
/// per process.
double triad_bandwidth_cached(int threads);

/// The compulsory traffic of one explicit step with the cst kernel [bytes], every array read or
/// written once (docs/spring-model.md, "The roofline of the explicit step"): per triangle its
/// nodes (3 int) and gradient (7 doubles), 68 B; per particle, 2 dofs of 8 B for each of u read
/// twice (update, forces) and written, v read and written, f read, written and read for
/// ownership, f_ext and 1/m read: 10 passes, 160 B.
inline double compulsory_step_bytes(double n_triangles, double n_particles) {
  return 68.0 * n_triangles + 160.0 * n_particles;
}

} // namespace psm::bench
