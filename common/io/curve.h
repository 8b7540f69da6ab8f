#pragma once
// The force-displacement curve of a run, one format for every solver (docs/results.md):
// curve.csv with the header `step,time,displacement,force,broken`, one row per sample, numbers
// at full precision. Readers find columns by their header name, never by position.
//   step          sample index: the time step (explicit), the event (event-driven,
//                 sequentially linear) or the load increment (incremental FEM)
//   time          loading time [s] (event-driven: the load factor times the loading duration)
//   displacement  mean displacement of the curve side's particles in the loading direction [m]
//   force         sum of the internal forces on them in the same direction [N]: the reaction,
//                 positive when the side is loaded in its loading direction
//   broken        springs broken (particle-spring) or triangles cracked (FEM) so far
//   reaction_*    the reactions of the constrained selectors [N] (cases::reaction_groups):
//                 the summary's keys, the force the supports exert on the body, global axes
#include <string>
#include <vector>

namespace psm::io {

struct CurvePoint {
  long step = 0;
  double time = 0.0;
  double displacement = 0.0;
  double force = 0.0;
  long broken = 0;
  /// The reactions of the constrained selectors, in the order of write_curve's names.
  std::vector<double> reactions{};
};

/// What both solvers report of a curve, one definition each (docs/results.md).
struct CurveStats {
  long peak_index = 0;     ///< into the curve
  double peak_force = 0.0; ///< the first peak [N]
  double displacement_at_peak = 0.0;
  double elastic_stiffness = 0.0;        ///< [N/m]
  double final_force_ratio = 0.0;        ///< force at the last point / peak force
  double final_displacement_ratio = 0.0; ///< displacement at the last point / at the peak
  double snap_back_ratio = 0.0;          ///< smallest |displacement| after the peak / at the peak
};
/// A drop: once something has broken, the force falls below this fraction of the largest force
/// so far. Below 1 enough to pass over the oscillations of an explicit run and the saw-teeth of a
/// sequentially linear analysis with a softening law (measured: dips to 0.87 of the envelope on
/// hard-refinement with G_ft = 10 J/m^2), which are not drops of the structure.
inline constexpr double kPeakDrop = 0.75;
/// The first peak is the largest force up to the first drop (a force that rises again after a
/// drop does not move it); its point is the first one within a relative 1e-9 of it (the start
/// of a plateau). The elastic stiffness is the least-squares slope of force on displacement over
/// the points before the peak whose force is within 10-50 % of it, or, with fewer than two such
/// points, the secant to the first point after the origin.
CurveStats curve_stats(const std::vector<CurvePoint>& curve);

/// The search for the first peak, point by point: a driver that samples its curve feeds it every
/// step and keeps the peak and the first drop among its samples (`keep`), so that curve_stats
/// of the sampled curve finds the peak of every step.
class FirstPeak {
public:
  /// Takes the next point; false once the first drop was seen (the peak is settled).
  bool add(const CurvePoint& p);
  bool settled() const { return dropped_; }
  const CurvePoint& peak() const { return peak_; }
  const CurvePoint& drop() const { return drop_; } ///< valid once settled()
  /// Inserts the peak (and the drop) into a curve sorted by step, where they are missing.
  void keep(std::vector<CurvePoint>& curve) const;

private:
  CurvePoint peak_, drop_;
  double running_ = 0.0;
  bool started_ = false, dropped_ = false;
};

/// The header every curve.csv starts with.
inline constexpr const char* kCurveHeader = "step,time,displacement,force,broken";

/// Writes path atomically (temporary file, then rename): kCurveHeader, then a column per
/// reaction name. Throws std::logic_error for a point with another number of reactions.
void write_curve(const std::string& path, const std::vector<CurvePoint>& curve,
                 const std::vector<std::string>& reaction_names = {});

/// A CSV table read by column name.
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  /// Index of a column; throws std::runtime_error naming the file and the columns it has.
  int column(const std::string& name) const;
  std::string file;
};
/// Reads a numeric CSV file with a header line. Throws std::runtime_error naming the file and
/// the line for a missing file, an empty file, a row with another number of fields or a field
/// that is not a finite number.
Table read_table(const std::string& path);

/// The (displacement, force) columns of a curve file, found by name.
struct ForceDisplacement {
  std::vector<double> displacement, force;
};
ForceDisplacement read_force_displacement(const std::string& path);

} // namespace psm::io
