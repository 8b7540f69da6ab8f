#include "solver/bench/roofline.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <vector>

#include <omp.h>

namespace psm::bench {

double triad_bandwidth(std::size_t n, int threads, int passes) {
  std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
  const double s = 3.0;
  std::vector<double> rate;
  const long count = static_cast<long>(n);
  for (int p = 0; p <= passes; ++p) { // pass 0 warms up (not timed); the vectors' pages are
                                      // already touched by their construction
    const auto t0 = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(static)
    for (long i = 0; i < count; ++i)
      a[i] = b[i] + s * c[i]; // STREAM triad
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (p > 0) rate.push_back(24.0 * static_cast<double>(n) / seconds);
  }
  std::nth_element(rate.begin(), rate.begin() + rate.size() / 2, rate.end());
  volatile double sink = a[n / 2]; // keep the stores
  (void)sink;
  return rate[rate.size() / 2];
}

double triad_bandwidth_cached(int threads) {
  static std::map<int, double> measured;
  auto it = measured.find(threads);
  if (it == measured.end())
    it = measured.emplace(threads, triad_bandwidth(1u << 24, threads, 7)).first;
  return it->second;
}

} // namespace psm::bench
