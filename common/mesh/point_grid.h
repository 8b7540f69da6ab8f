#pragma once
// A uniform grid hash over a bounding box for neighbour queries among particles (Poisson-disc
// sampling, merging duplicates): O(1) per query for a query radius of about a cell.
#include "common/mesh/geometry.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace psm::mesh::detail {

class PointGrid {
public:
  PointGrid(BoundingBox box, double cell) : box_(box), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil(box.width() / cell)) + 1);
    ny_ = std::max(1, static_cast<int>(std::ceil(box.height() / cell)) + 1);
    head_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  }

  void insert(int id, Point p) {
    const std::size_t c = static_cast<std::size_t>(iy(p.y)) * nx_ + ix(p.x);
    entries_.push_back({id, p, head_[c]});
    head_[c] = static_cast<int>(entries_.size()) - 1;
  }

  /// Calls f(id, point) for every inserted point within distance r of p (r <= a few cells).
  template <class F> void for_each_within(Point p, double r, F&& f) const {
    const int x0 = ix(p.x - r), x1 = ix(p.x + r), y0 = iy(p.y - r), y1 = iy(p.y + r);
    const double r2 = r * r;
    for (int j = y0; j <= y1; ++j)
      for (int i = x0; i <= x1; ++i)
        for (int e = head_[static_cast<std::size_t>(j) * nx_ + i]; e >= 0; e = entries_[e].next) {
          const double dx = entries_[e].p.x - p.x, dy = entries_[e].p.y - p.y;
          if (dx * dx + dy * dy <= r2) f(entries_[e].id, entries_[e].p);
        }
  }

  /// The first inserted point (in insertion order of its cell) within r of p, or -1.
  int any_within(Point p, double r) const {
    int found = -1;
    for_each_within(p, r, [&](int id, Point) {
      if (found < 0 || id < found) found = id;
    });
    return found;
  }

private:
  struct Entry {
    int id;
    Point p;
    int next;
  };
  int ix(double x) const {
    const double c = std::floor((x - box_.x_min) / cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(nx_ - 1)));
  }
  int iy(double y) const {
    const double c = std::floor((y - box_.y_min) / cell_);
    return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(ny_ - 1)));
  }

  BoundingBox box_;
  double cell_;
  int nx_, ny_;
  std::vector<int> head_;
  std::vector<Entry> entries_;
};

} // namespace psm::mesh::detail
