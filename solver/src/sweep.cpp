// A case's sweeps: every variant into its own folder, and one table over all of them.
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "common/case/cli.h"
#include "common/io/atomic_file.h"
#include "common/io/build_info.h"
#include "common/io/run_folder.h"
#include "solver/src/run_case.h"

namespace psm::spring {

namespace {

// Columns of the table, in this order, where any run has them.
const std::vector<std::string> kColumns = {
    "distribution", "spacing", "calibration", "method", "n_particles", "n_triangles",
    "min_angle_deg", "obtuse_fraction", "n_indefinite_triangles", "factorization", "E2",
    "E2_error", "nu2", "nu2_error", "ux_max_diff_rel", "ux_rms_diff_rel", "criterion",
    "peak_force", "peak_stress", "displacement_at_peak", "elastic_stiffness", "broken_springs",
    "explicit_steps", "explicit_vs_static", "l2_error", "l2_error_relative", "energy_error",
    "energy_error_relative", "point_stress_error", "solve_seconds", "wall_seconds", "status"};

std::string cell(const Summary& s, const std::string& key) {
  const Summary::Value* v = s.find(key);
  return v ? Summary::format(*v) : "";
}

}  // namespace

std::vector<Summary> run_sweep(const std::string& case_file,
                               const std::vector<cases::Override>& overrides,
                               const std::string& out_dir, bool verbose) {
  const cases::Registries reg = solver_registries();
  const cases::CaseSpec base = cases::load_case(case_file, overrides, reg);
  const std::vector<cases::Variant> variants = cases::expand_sweeps(base);
  std::optional<io::FolderLock> lock; // one sweep at a time into out_dir
  if (!out_dir.empty()) io::prepare_folder(out_dir), lock.emplace(out_dir);
  std::vector<Summary> summaries;
  int index = 0;
  for (const cases::Variant& variant : variants) {
    ++index;
    std::vector<cases::Override> all = overrides;
    all.insert(all.end(), variant.overrides.begin(), variant.overrides.end());
    std::string folder = variant.id;
    for (char& c : folder)
      if (c == ',' || c == '=' || c == '/') c = c == '=' ? '-' : '_';
    const std::string dir = out_dir + "/" + folder;
    Summary s;
    std::optional<CaseRun> run;
    try {
      cases::run_into_folder(
          out_dir.empty() ? "" : dir, base.name,
          [&](const std::string& d) {
            run.emplace(cases::load_case(case_file, all, reg), d, variant.id), run->run();
          },
          [&] {
            Summary f = run ? run->summary() : Summary();
            f.set("variant", variant.id);
            return f;
          });
      s = run->summary();
    } catch (const std::exception& e) {
      if (run) s = run->summary();
      s.set("case", base.name);
      s.set("variant", variant.id);
      s.set("status", std::string("failed"));
      s.set("error", std::string(e.what()));
    }
    if (verbose)
      std::cerr << "[" << index << "/" << variants.size() << "] " << variant.id << ": "
                << cell(s, "status") << (s.find("error") ? " — " + cell(s, "error") : "") << "\n";
    summaries.push_back(std::move(s));
  }
  if (out_dir.empty()) return summaries;

  std::vector<std::string> columns = {"variant"};
  for (const std::string& c : kColumns)
    for (const Summary& s : summaries)
      if (s.find(c)) {
        columns.push_back(c);
        break;
      }
  io::AtomicFile csv(out_dir + "/table.csv");
  io::AtomicFile md(out_dir + "/table.md");
  md.stream() << "# " << base.name << " (particle-spring solver)\n\n"
              << base.description << "\n\nExpected: " << base.expected << "\n\n"
              << "Produced by `psm sweep " << case_file << "`; " << io::build_identity()
              << ". Material: E = " << std::setprecision(6) << base.material.youngs_modulus
              << " Pa, nu = " << base.material.poissons_ratio << ", "
              << cases::to_string(base.material.plane_state) << ".\n\n|";
  for (size_t i = 0; i < columns.size(); ++i) {
    csv.stream() << (i ? "," : "") << columns[i];
    md.stream() << ' ' << columns[i] << " |";
  }
  csv.stream() << '\n';
  md.stream() << "\n|";
  for (size_t i = 0; i < columns.size(); ++i) md.stream() << "---|";
  md.stream() << '\n';
  for (const Summary& s : summaries) {
    md.stream() << '|';
    for (size_t i = 0; i < columns.size(); ++i) {
      std::string text = cell(s, columns[i]);
      for (char& c : text)  // keep the CSV plain (no quoting) for awk and gnuplot
        if (c == ',') c = ';';
      csv.stream() << (i ? "," : "") << text;
      md.stream() << ' ' << text << " |";
    }
    csv.stream() << '\n';
    md.stream() << '\n';
  }
  csv.commit();
  md.commit();
  return summaries;
}

}  // namespace psm::spring
