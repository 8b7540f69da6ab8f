#pragma once
// For the tests that run psm and psm_fem as a user would (processes, result files): running a
// command, reading field.csv and numbers from summary.json.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace psm::reference_fem::testing {

/// field.csv: particle,x,y,ux,uy.
struct Field {
  std::vector<double> x, y, ux, uy;
};

inline Field read_field(const std::string& path) {
  std::ifstream in(path);
  Field f;
  std::string line;
  std::getline(in, line); // header
  while (std::getline(in, line)) {
    std::stringstream s(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(s, cell, ','))
      v.push_back(std::stod(cell));
    if (v.size() < 5) continue;
    f.x.push_back(v[1]), f.y.push_back(v[2]), f.ux.push_back(v[3]), f.uy.push_back(v[4]);
  }
  return f;
}

/// The exit status of a shell command (-1 if it did not exit normally).
inline int exit_status(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A number of a flat summary.json ("key": value); NaN if absent.
inline double summary_number(const std::string& json, const std::string& key) {
  const std::string tag = "\"" + key + "\": ";
  const std::size_t at = json.find(tag);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  return std::strtod(json.c_str() + at + tag.size(), nullptr);
}

/// How often `what` occurs in `text`.
inline int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

/// The values of the DataArray `name` of an ASCII VTU file (mesh::write_vtu's layout: the
/// values follow the opening tag's line), in file order; empty where there is none.
inline std::vector<double> vtu_array(const std::string& vtu, const std::string& name) {
  std::vector<double> values;
  const std::size_t at = vtu.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return values;
  const std::size_t begin = vtu.find('\n', at), end = vtu.find("</DataArray>", at);
  std::istringstream in(vtu.substr(begin, end - begin));
  for (double v; in >> v;)
    values.push_back(v);
  return values;
}

/// The names of the DataArrays of `section` (PointData or CellData) of an ASCII VTU file.
inline std::vector<std::string> vtu_names(const std::string& vtu, const std::string& section) {
  std::vector<std::string> names;
  const std::size_t begin = vtu.find("<" + section + ">"), end = vtu.find("</" + section + ">");
  for (std::size_t at = vtu.find("Name=\"", begin); at < end; at = vtu.find("Name=\"", at + 1))
    names.push_back(vtu.substr(at + 6, vtu.find('"', at + 6) - at - 6));
  return names;
}

} // namespace psm::reference_fem::testing
