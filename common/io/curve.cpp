#include "common/io/curve.h"

#include "common/io/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace psm::io {

void write_curve(const std::string& path, const std::vector<CurvePoint>& curve,
                 const std::vector<std::string>& reaction_names) {
  AtomicFile f(path); // precision 17: the file round-trips
  f.stream() << kCurveHeader;
  for (const std::string& n : reaction_names)
    f.stream() << ',' << n;
  f.stream() << '\n';
  for (const CurvePoint& p : curve) {
    if (p.reactions.size() != reaction_names.size())
      throw std::logic_error(path + ": curve point " + std::to_string(p.step) + " has " +
                             std::to_string(p.reactions.size()) + " reactions, the header " +
                             std::to_string(reaction_names.size()));
    f.stream() << p.step << ',' << p.time << ',' << p.displacement << ',' << p.force << ','
               << p.broken;
    for (double r : p.reactions)
      f.stream() << ',' << r;
    f.stream() << '\n';
  }
  f.commit();
}

CurveStats curve_stats(const std::vector<CurvePoint>& curve) {
  CurveStats s;
  if (curve.empty()) return s;
  FirstPeak first;
  for (const CurvePoint& p : curve)
    if (!first.add(p)) break;
  const double peak = first.peak().force;
  size_t k = 0;
  while (k + 1 < curve.size() && curve[k].force < (1.0 - 1e-9) * peak)
    ++k;
  s.peak_index = static_cast<long>(k);
  s.peak_force = curve[k].force;
  s.displacement_at_peak = curve[k].displacement;
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < k; ++i) {
    const CurvePoint& c = curve[i];
    if (c.force < 0.1 * s.peak_force || c.force > 0.5 * s.peak_force) continue;
    n += 1, sx += c.displacement, sy += c.force;
    sxx += c.displacement * c.displacement, sxy += c.displacement * c.force;
  }
  const double den = n * sxx - sx * sx;
  if (n >= 2 && den > 0.0) {
    s.elastic_stiffness = (n * sxy - sx * sy) / den;
  } else {
    for (size_t i = 0; i <= k; ++i)
      if (curve[i].displacement != 0.0) {
        s.elastic_stiffness = curve[i].force / curve[i].displacement;
        break;
      }
  }
  if (s.peak_force != 0.0) s.final_force_ratio = curve.back().force / s.peak_force;
  if (s.displacement_at_peak != 0.0) {
    s.final_displacement_ratio = curve.back().displacement / s.displacement_at_peak;
    double d_min = std::abs(s.displacement_at_peak);
    for (size_t j = k + 1; j < curve.size(); ++j)
      d_min = std::min(d_min, std::abs(curve[j].displacement));
    s.snap_back_ratio = d_min / std::abs(s.displacement_at_peak);
  }
  return s;
}

bool FirstPeak::add(const CurvePoint& p) {
  if (dropped_) return false;
  running_ = std::max(running_, p.force);
  if (p.broken > 0 && p.force < kPeakDrop * running_) { // the first drop ends the search
    drop_ = p, dropped_ = true;
    return false;
  }
  if (!started_ || p.force > peak_.force) peak_ = p, started_ = true;
  return true;
}

void FirstPeak::keep(std::vector<CurvePoint>& curve) const {
  const auto insert = [&](const CurvePoint& p) {
    const auto at = std::lower_bound(curve.begin(), curve.end(), p.step,
                                     [](const CurvePoint& c, long s) { return c.step < s; });
    if (at == curve.end() || at->step != p.step) curve.insert(at, p);
  };
  if (started_) insert(peak_);
  if (dropped_) insert(drop_);
}

int Table::column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  std::string have;
  for (const std::string& c : columns)
    have += (have.empty() ? "" : ", ") + c;
  throw std::runtime_error(file + ": no column '" + name + "' (the header has: " + have + ")");
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ','))
    out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
} // namespace

Table read_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  Table t;
  t.file = path;
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw std::runtime_error(path + ": empty (no header)");
  if (line.back() == '\r') line.pop_back();
  t.columns = split(line);
  for (long n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != t.columns.size())
      throw std::runtime_error(path + ": line " + std::to_string(n) + " has " +
                               std::to_string(fields.size()) + " fields, the header " +
                               std::to_string(t.columns.size()));
    std::vector<double> row;
    for (size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || *end != '\0' || !std::isfinite(v))
        throw std::runtime_error(path + ": line " + std::to_string(n) + ", column " + t.columns[i] +
                                 ": '" + fields[i] + "' is not a finite number");
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

ForceDisplacement read_force_displacement(const std::string& path) {
  const Table t = read_table(path);
  const int d = t.column("displacement"), f = t.column("force");
  ForceDisplacement out;
  for (const std::vector<double>& r : t.rows) {
    out.displacement.push_back(r[d]);
    out.force.push_back(r[f]);
  }
  return out;
}

} // namespace psm::io
