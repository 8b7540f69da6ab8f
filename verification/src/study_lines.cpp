#include "verification/src/study_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace psm::verification {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string override_of(const RunSpec& r, const std::string& key) {
  for (const auto& [k, v] : r.overrides)
    if (k == key) return v;
  return "";
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

/// log-log interpolation of (a, b) at t: the log of the result linear in the log of the key.
double log_lerp(double key_a, double key_b, double val_a, double val_b, double key) {
  const double s = (std::log(key) - std::log(key_a)) / (std::log(key_b) - std::log(key_a));
  return std::exp(std::log(val_a) + s * (std::log(val_b) - std::log(val_a)));
}

struct Raw {
  std::vector<double> x, q;
};

} // namespace

std::vector<Line> study_lines(const Study& study, const std::vector<RunOutcome>& outcomes) {
  if (!study.lines) return {};
  const LinesSpec& spec = *study.lines;
  std::vector<std::string> names;
  // line -> along value (declared text) -> the quantities of its usable runs
  std::map<std::string, std::map<std::string, Raw>> raw;
  std::map<std::string, std::vector<std::string>> missing;
  std::map<std::string, std::vector<std::string>> order; // along values in first-seen order
  for (size_t i = 0; i < study.runs.size() && i < outcomes.size(); ++i) {
    const std::string& name = study.run_lines[i];
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    const std::string along = override_of(study.runs[i], spec.along);
    std::vector<std::string>& seen = order[name];
    if (std::find(seen.begin(), seen.end(), along) == seen.end()) seen.push_back(along);
    const RunSummary& s = outcomes[i].summary;
    const std::string status = s.count("status") ? s.at("status") : "?";
    const std::optional<double> x = number(s, spec.x), q = number(s, spec.y);
    if (status != "ok" || !x || !q) {
      missing[name].push_back(spec.along + " = " + along + ": " +
                              (status != "ok" ? status : "no " + (x ? spec.y : spec.x)));
      continue;
    }
    raw[name][along].x.push_back(*x);
    raw[name][along].q.push_back(*q);
  }
  std::vector<Line> out;
  for (const std::string& name : names) {
    Line line{name, {}, missing[name]};
    for (const std::string& along : order[name]) {
      const auto it = raw[name].find(along);
      if (it == raw[name].end()) continue;
      const Raw& r = it->second;
      double y = median(r.q);
      if (!spec.relative_to.empty()) {
        const auto ref = raw[spec.relative_to].find(along);
        if (ref == raw[spec.relative_to].end() || median(ref->second.q) == 0.0) {
          line.missing.push_back(spec.along + " = " + along + ": no " + spec.relative_to + " run");
          continue;
        }
        y = std::abs(y / median(ref->second.q) - 1.0);
      }
      const std::optional<double> a = parse_number(along);
      line.points.push_back({along, a ? *a : 0.0, static_cast<int>(r.x.size()), median(r.x),
                             *std::min_element(r.x.begin(), r.x.end()),
                             *std::max_element(r.x.begin(), r.x.end()), std::abs(y)});
    }
    std::stable_sort(
        line.points.begin(), line.points.end(),
        [](const LinePoint& a, const LinePoint& b) { return a.along_value > b.along_value; });
    out.push_back(std::move(line));
  }
  return out;
}

Reach cost_to_reach(const Line& line, double target, bool extrapolate) {
  const std::vector<LinePoint>& p = line.points;
  Reach r;
  for (size_t i = 0; i < p.size(); ++i) {
    if (p[i].y > target) continue;
    if (i == 0 || p[i].y <= 0.0 || p[i - 1].y == p[i].y) {
      r.kind = i == 0 ? Reach::Kind::at_coarsest : Reach::Kind::reached;
      r.x = p[i].x, r.along_value = p[i].along_value;
      return r;
    }
    r.kind = Reach::Kind::reached;
    r.x = log_lerp(p[i - 1].y, p[i].y, p[i - 1].x, p[i].x, target);
    r.along_value = log_lerp(p[i - 1].y, p[i].y, p[i - 1].along_value, p[i].along_value, target);
    return r;
  }
  const size_t n = p.size();
  // Extrapolate along the finest step only where it still lowers the error: the spacing on the
  // observed order of that step; the cost as the unknowns grow, (h_finest / h)^2 times the
  // finest run's (a lower bound for any solver whose cost is at least linear in the unknowns).
  if (extrapolate && n >= 2 && p[n - 1].y > 0.0 && p[n - 1].y < p[n - 2].y &&
      p[n - 1].along_value > 0.0 && p[n - 2].along_value > 0.0) {
    r.kind = Reach::Kind::extrapolated;
    r.along_value =
        log_lerp(p[n - 2].y, p[n - 1].y, p[n - 2].along_value, p[n - 1].along_value, target);
    r.x = p[n - 1].x * std::pow(p[n - 1].along_value / r.along_value, 2.0);
  }
  return r;
}

std::string lines_dat(const std::vector<Line>& lines) {
  std::ostringstream out;
  out.precision(10);
  bool first = true;
  for (const Line& l : lines) {
    if (l.points.empty()) continue;
    if (!first) out << "\n\n";
    first = false;
    std::string name = l.name;
    std::replace(name.begin(), name.end(), '"', '\'');
    out << '"' << name << "\" x x_min x_max y along\n";
    for (const LinePoint& p : l.points)
      out << p.x << ' ' << p.x_min << ' ' << p.x_max << ' ' << p.y << ' ' << p.along_value << '\n';
  }
  return out.str();
}

std::string lines_markdown(const Study& study, const std::vector<Line>& lines) {
  if (!study.lines) return "";
  const LinesSpec& spec = *study.lines;
  const auto along = [&](double v) { return fmt("%.4g", v * spec.along_scale); };
  const auto cost = [](double v) { return fmt("%.3g", v); };
  std::ostringstream out;
  // The points: every along value of any line, coarsest first.
  std::vector<double> values;
  for (const Line& l : lines)
    for (const LinePoint& p : l.points)
      if (std::find(values.begin(), values.end(), p.along_value) == values.end())
        values.push_back(p.along_value);
  std::sort(values.rbegin(), values.rend());
  int n_rep = 0;
  for (const Line& l : lines)
    for (const LinePoint& p : l.points)
      n_rep = std::max(n_rep, p.n);
  out << "| method |";
  for (double v : values)
    out << ' ' << spec.along_label << " = " << along(v) << " |";
  out << "\n|---|";
  for (size_t i = 0; i < values.size(); ++i)
    out << "---|";
  out << '\n';
  for (const Line& l : lines) {
    out << "| " << l.name << " |";
    for (double v : values) {
      const auto p = std::find_if(l.points.begin(), l.points.end(),
                                  [&](const LinePoint& q) { return q.along_value == v; });
      if (p == l.points.end())
        out << " — |";
      else
        out << ' ' << fmt("%.2e", p->y) << ": " << cost(p->x)
            << (p->n > 1 ? " [" + cost(p->x_min) + ", " + cost(p->x_max) + "]" : "") << " |";
    }
    out << '\n';
  }
  out << "\nCells: " << spec.y_label << ": " << spec.x_label;
  if (n_rep > 1) out << ", median [range] over up to " << n_rep << " repetitions";
  out << "; — not run or failed.\n";
  for (const Line& l : lines)
    for (const std::string& m : l.missing)
      out << "Missing: " << l.name << ", " << m << ".\n";
  if (!spec.targets.empty()) {
    out << "\n| method |";
    for (double t : spec.targets)
      out << ' ' << spec.x_label << " to reach " << fmt("%.0e", t) << " |";
    out << "\n|---|";
    for (size_t i = 0; i < spec.targets.size(); ++i)
      out << "---|";
    out << '\n';
    for (const Line& l : lines) {
      out << "| " << l.name << " |";
      for (double t : spec.targets) {
        const Reach r = cost_to_reach(l, t);
        if (r.kind == Reach::Kind::reached)
          out << ' ' << cost(r.x) << " (" << spec.along_label << " ≈ " << along(r.along_value)
              << ") |";
        else if (r.kind == Reach::Kind::at_coarsest)
          out << " ≤ " << cost(r.x) << " (the coarsest run, " << spec.along_label << " = "
              << along(r.along_value) << ") |";
        else
          out << " not reached |";
      }
      out << '\n';
    }
    out << "\nInterpolated on the log-log line between the two runs that bracket the error; "
           "\"≤\": the coarsest run is already below it; \"not reached\": no run of the line is.\n";
  }
  for (const auto& [cheap_name, accurate_name] : spec.match) {
    const auto find = [&](const std::string& name) {
      return std::find_if(lines.begin(), lines.end(),
                          [&](const Line& l) { return l.name == name; });
    };
    const auto cheap = find(cheap_name), accurate = find(accurate_name);
    if (cheap == lines.end() || accurate == lines.end()) continue;
    out << "\nWhat " << cheap_name << " costs at the errors " << accurate_name << " reaches:\n\n";
    for (const LinePoint& p : accurate->points) {
      const Reach r = cost_to_reach(*cheap, p.y, true);
      out << "- " << accurate_name << " at " << spec.along_label << " = " << along(p.along_value)
          << ": " << fmt("%.2e", p.y) << " in " << cost(p.x) << " (" << spec.x_label << "); "
          << cheap_name;
      switch (r.kind) {
      case Reach::Kind::reached:
        out << " interpolated: " << cost(r.x) << " (" << fmt("%.2g", r.x / p.x) << " times) at "
            << spec.along_label << " ≈ " << along(r.along_value);
        break;
      case Reach::Kind::at_coarsest:
        out << " ≤ " << cost(r.x) << " (its coarsest run)";
        break;
      case Reach::Kind::extrapolated:
        out << " would need " << spec.along_label << " ≈ "
            << fmt("%.3g", r.along_value * spec.along_scale)
            << " (extrapolated on the order of its finest step) and at least " << cost(r.x) << " ("
            << fmt("%.2g", r.x / p.x) << " times; its finest run's cost times the growth "
            << "of the unknowns, (h_finest / h)^2)";
        break;
      case Reach::Kind::not_reached:
        out << " not reached (and its finest step does not lower the error)";
        break;
      }
      out << ".\n";
    }
  }
  return out.str();
}

} // namespace psm::verification
