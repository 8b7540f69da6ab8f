#include "common/cases/sweep.h"

#include "common/io/atomic_file.h"
#include "common/io/build_info.h"
#include "common/io/run_folder.h"

#include <iomanip>
#include <iostream>
#include <optional>

namespace psm::cases {

namespace {

// Columns of the table, in this order, where any run has them.
const std::vector<std::string> kColumns = {"distribution",
                                           "spacing",
                                           "calibration",
                                           "method",
                                           "n_particles",
                                           "n_triangles",
                                           "min_angle_deg",
                                           "obtuse_fraction",
                                           "n_indefinite_triangles",
                                           "factorization",
                                           "n_dofs",
                                           "linear_solver",
                                           "E2",
                                           "E2_exact",
                                           "E2_error",
                                           "nu2",
                                           "nu2_exact",
                                           "nu2_error",
                                           "ux_max_diff_rel",
                                           "ux_rms_diff_rel",
                                           "criterion",
                                           "peak_force",
                                           "peak_stress",
                                           "displacement_at_peak",
                                           "elastic_stiffness",
                                           "broken_springs",
                                           "explicit_steps",
                                           "explicit_vs_static",
                                           "l2_error",
                                           "l2_error_relative",
                                           "energy_error",
                                           "energy_error_relative",
                                           "point_stress_error",
                                           "solve_seconds",
                                           "wall_seconds",
                                           "status"};

std::string cell(const io::Summary& s, const std::string& key) {
  const io::Summary::Value* v = s.find(key);
  return v ? io::Summary::format(*v) : "";
}

void write_tables(const std::string& case_file, const std::vector<Override>& overrides,
                  const CaseSpec& base, const std::string& out_dir, const std::string& solver,
                  const std::string& program, const std::vector<io::Summary>& summaries) {
  std::vector<std::string> columns = {"variant"};
  for (const std::string& c : kColumns)
    for (const io::Summary& s : summaries)
      if (s.find(c)) {
        columns.push_back(c);
        break;
      }
  io::AtomicFile csv(out_dir + "/table.csv");
  io::AtomicFile md(out_dir + "/table.md");
  std::string sets; // the overrides, as given on the command line
  for (const Override& o : overrides)
    sets += " --set " + o.key + "=" + o.value;
  md.stream() << "# " << base.name << " (" << solver << ")\n\n"
              << base.description << "\n\nExpected: " << base.expected << "\n\n"
              << "Produced by `" << program << " " << case_file << sets << "`; "
              << io::build_identity() << ". Material"
              << (overrides.empty() ? "" : " (after the overrides)")
              << ": E = " << std::setprecision(6) << base.material.youngs_modulus
              << " Pa, nu = " << base.material.poissons_ratio << ", "
              << to_string(base.material.plane_state) << ".\n\n";
  if (!overrides.empty()) // the file's text was written for the file's values
    md.stream() << "The description and the expected answer above are the case file's, for its "
                   "own values; this table was made with"
                << sets
                << ": the `E2_exact` and "
                   "`nu2_exact` columns, where present, are those of the overridden material.\n\n";
  md.stream() << '|';
  for (size_t i = 0; i < columns.size(); ++i) {
    csv.stream() << (i ? "," : "") << columns[i];
    md.stream() << ' ' << columns[i] << " |";
  }
  csv.stream() << '\n';
  md.stream() << "\n|";
  for (size_t i = 0; i < columns.size(); ++i)
    md.stream() << "---|";
  md.stream() << '\n';
  for (const io::Summary& s : summaries) {
    md.stream() << '|';
    for (size_t i = 0; i < columns.size(); ++i) {
      std::string text = cell(s, columns[i]);
      for (char& c : text) // keep the CSV plain (no quoting) for gnuplot
        if (c == ',') c = ';';
      csv.stream() << (i ? "," : "") << text;
      md.stream() << ' ' << text << " |";
    }
    csv.stream() << '\n';
    md.stream() << '\n';
  }
  csv.commit();
  md.commit();
}

} // namespace

int report_sweep(const std::vector<io::Summary>& summaries, const std::string& out_dir) {
  size_t n_failed = 0;
  for (const io::Summary& s : summaries)
    if (cell(s, "status") != "ok") ++n_failed;
  std::cout << summaries.size() - n_failed << " of " << summaries.size() << " variants ok"
            << (out_dir.empty() ? "" : "; table in " + out_dir + "/table.md") << "\n";
  return n_failed ? 1 : 0;
}

std::string variant_folder(const std::string& variant_id) {
  std::string folder = variant_id;
  for (char& c : folder)
    if (c == ',' || c == '=' || c == '/') c = c == '=' ? '-' : '_';
  return folder;
}

std::vector<io::Summary> run_sweep(const std::string& case_file,
                                   const std::vector<Override>& overrides,
                                   const Registries& registries, const std::string& out_dir,
                                   bool verbose, const std::string& solver,
                                   const std::string& program, const RunVariant& run) {
  const CaseSpec base = load_case(case_file, overrides, registries);
  const std::vector<Variant> variants = expand_sweeps(base);
  std::optional<io::FolderLock> lock; // one sweep at a time into out_dir
  if (!out_dir.empty()) io::prepare_folder(out_dir), lock.emplace(out_dir);
  std::vector<io::Summary> summaries;
  int index = 0;
  for (const Variant& variant : variants) {
    ++index;
    std::vector<Override> all = overrides;
    all.insert(all.end(), variant.overrides.begin(), variant.overrides.end());
    const std::string dir = out_dir.empty() ? "" : out_dir + "/" + variant_folder(variant.id);
    io::Summary s, partial;
    try {
      s = run(all, dir, variant.id, partial);
    } catch (const std::exception& e) {
      s = partial;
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
  if (!out_dir.empty())
    write_tables(case_file, overrides, base, out_dir, solver, program, summaries);
  return summaries;
}

} // namespace psm::cases
