#pragma once
// Planar domains bounded by straight segments and circular arcs (the dog-bone needs arcs).
#include <string>
#include <variant>
#include <vector>

namespace psm::mesh {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct BoundingBox {
  double x_min, y_min, x_max, y_max;
  double width() const { return x_max - x_min; }
  double height() const { return y_max - y_min; }
};

/// Straight boundary piece from a to b.
struct Segment {
  Point a, b;
};

/// Circular boundary piece: centre, radius, and the polar angles (radians) of its start and
/// end point; it runs counter-clockwise when angle_end > angle_begin, clockwise otherwise.
struct Arc {
  Point center;
  double radius;
  double angle_begin;
  double angle_end;
};

using Curve = std::variant<Segment, Arc>;

/// A simply connected domain: one closed loop of curves, counter-clockwise, each curve starting
/// where the previous one ends. Corners (curve end points) always become particles.
class Domain {
public:
  explicit Domain(std::vector<Curve> boundary);

  static Domain rectangle(double x0, double y0, double width, double height);
  /// Dog-bone: grips of width grip_width, a gauge of width gauge_width and length gauge_length,
  /// joined by arcs of radius fillet_radius tangent to the gauge; total length total_length,
  /// bottom edge on y = 0, centred on x = 0.
  static Domain dogbone(double total_length, double grip_width, double gauge_width,
                        double gauge_length, double fillet_radius);

  const std::vector<Curve>& boundary() const { return boundary_; }
  BoundingBox bounding_box() const { return bbox_; }
  double perimeter() const { return perimeter_; }
  double area() const;
  bool contains(Point p) const;                ///< strictly inside or on the boundary
  double distance_to_boundary(Point p) const;  ///< unsigned distance
  /// Point at arc-length s in [0, perimeter) along the loop, and the inverse for a point on the
  /// boundary (projection onto the nearest curve).
  Point point_at(double s) const;
  double arc_length_of(Point p) const;
  /// Is it an axis-aligned rectangle (four segments)? Some distributions have an exact
  /// construction there (the equilateral lattice, the alternating-diagonal grid).
  bool is_axis_aligned_rectangle() const;

private:
  std::vector<Curve> boundary_;
  std::vector<double> curve_start_;  ///< arc length at which each curve begins
  BoundingBox bbox_{};
  double perimeter_ = 0.0;
};

double curve_length(const Curve& c);
Point curve_point(const Curve& c, double t);  ///< t in [0, 1]

}  // namespace psm::mesh
