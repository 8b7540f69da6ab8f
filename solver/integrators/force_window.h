#pragma once
// The explicit driver's smoothed force (docs/failure.md, "Force measure"): the mean of the
// reaction over a trailing window of n steps. With the window one wave round trip of the
// specimen, 2 L / c_p (the period of its fundamental mode along the load), the mean cancels that
// mode; on a ramp it lags by half the window (the error bound reported with it). n = 1: the
// per-step reaction itself.
#include <cstddef>
#include <vector>

namespace psm::solver {

class ForceWindow {
public:
  explicit ForceWindow(long n) : n_(n < 1 ? 1 : n), ring_(static_cast<size_t>(n_), 0.0) {}
  long size() const { return n_; }
  /// Takes the next step's force; returns the mean over the last n steps (over the steps so far
  /// while fewer than n have been seen).
  double add(double f) {
    if (n_ == 1) return f;
    const size_t slot = static_cast<size_t>(count_ % n_);
    if (count_ >= n_) sum_ -= ring_[slot];
    ring_[slot] = f;
    sum_ += f;
    ++count_;
    if (count_ % n_ == 0) { // the exact sum once a window: bounds the running sum's drift
      sum_ = 0.0;
      for (double x : ring_)
        sum_ += x;
    }
    return sum_ / static_cast<double>(count_ < n_ ? count_ : n_);
  }

private:
  long n_;
  std::vector<double> ring_;
  long count_ = 0;
  double sum_ = 0.0;
};

} // namespace psm::solver
