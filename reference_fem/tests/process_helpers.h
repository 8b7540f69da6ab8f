#pragma once
// For the tests that run psm and psm_fem as a user would (processes, result files): running a
// command, reading field.csv and numbers from summary.json.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace psm::fem::testing {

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

} // namespace psm::fem::testing
