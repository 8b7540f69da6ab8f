// The case loader: read the file, apply the overrides to the YAML tree, validate it against the
// schema (schema.cpp, schema_check.cpp), run the cross-field checks (case_cross_checks.cpp), fill
// a CaseSpec (case_readers.cpp), and check every value of every sweep axis by loading the case
// with it.
#include "common/cases/case_spec.h"

#include "common/cases/case_loader.h"
#include "common/cases/scene.h"
#include "common/cases/schema.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace psm::cases {
namespace fs = std::filesystem;
using loader::Source;

namespace {

/// The most variants a case's sweeps may give (README: Sweeps).
constexpr double kMaxVariants = 10000;

std::string message(const std::string& file, const std::string& key, const std::string& value,
                    const std::string& problem) {
  std::string m = file + ": ";
  if (!key.empty()) m += key + (value.empty() ? "" : " = " + value) + ": ";
  return m + problem;
}

CaseSpec build(const YAML::Node& raw, const Source& src, bool check_sweeps);

/// Every value of every sweep axis must itself give a valid case (the base with that override).
void check_sweep_values(const CaseSpec& spec, const YAML::Node& raw, const Source& src) {
  for (std::size_t i = 0; i < spec.sweeps.size(); ++i) {
    for (const auto& [key, values] : spec.sweeps[i].axes) {
      for (const auto& value : values) {
        try {
          YAML::Node copy = YAML::Clone(raw);
          copy.remove("sweeps");
          loader::apply_override(copy, Override{key, value}, src.file);
          build(copy, src, false);
        } catch (const CaseError& e) {
          const std::string inner =
              e.key() == key ? "" : e.key() + (e.value().empty() ? "" : " = " + e.value()) + ": ";
          throw CaseError(src.file, "sweeps." + std::to_string(i) + "." + key, value,
                          inner + e.problem());
        }
      }
    }
  }
}

CaseSpec build(const YAML::Node& raw, const Source& src, bool check_sweeps) {
  YAML::Node norm = schema::validate(raw, schema::Context{src.file, src.registries});
  loader::check_cross(norm, raw, src);
  const std::vector<std::pair<std::string, double>> constants =
      schema::check_expressions(norm, src.file);
  CaseSpec spec = loader::fill(norm);
  spec.file = src.file;
  spec.constants = constants;
  check_scene(spec);
  if (check_sweeps) {
    // The number of variants, before any is made (each is a run and a folder).
    double n_variants = 0.0;
    for (const Sweep& sweep : spec.sweeps) {
      double product = 1.0;
      for (const auto& axis : sweep.axes)
        product *= static_cast<double>(axis.second.size());
      n_variants += product;
    }
    if (n_variants > kMaxVariants)
      throw CaseError(src.file, "sweeps", schema::format_double(n_variants) + " variants",
                      "too many variants: at most " + schema::format_double(kMaxVariants) +
                          " (the product of each sweep's axis lengths, summed over the sweeps); "
                          "split the case or shorten its axes");
    check_sweep_values(spec, raw, src);
  }
  spec.effective_yaml = schema::emit(norm);
  return spec;
}

CaseSpec load(const std::string& text, const std::string& file, const fs::path& dir,
              const std::vector<Override>& overrides, const Registries& registries) {
  YAML::Node raw = loader::parse_text(text, file);
  for (const auto& o : overrides)
    loader::apply_override(raw, o, file);
  try {
    return build(raw, Source{file, dir, &registries}, true);
  } catch (const CaseError& e) {
    // An error at (or inside, or above) an overridden key is the override's.
    for (auto o = overrides.rbegin(); o != overrides.rend(); ++o)
      if (e.key() == o->key || loader::starts_with_key(e.key(), o->key) ||
          loader::starts_with_key(o->key, e.key()))
        throw CaseError(loader::override_source(file, *o), e.key(), e.value(), e.problem());
    throw;
  }
}

} // namespace

const std::vector<std::string>& builtin_selectors() {
  static const std::vector<std::string> names = {"bottom",   "top",         "left",
                                                 "right",    "bottom-left", "bottom-right",
                                                 "top-left", "top-right",   "point"};
  return names;
}

CaseError::CaseError(std::string file, std::string key, std::string value, std::string problem)
    : std::runtime_error(message(file, key, value, problem)), file_(std::move(file)),
      key_(std::move(key)), value_(std::move(value)), problem_(std::move(problem)) {}

CaseSpec load_case(const std::string& path, const std::vector<Override>& overrides,
                   const Registries& registries) {
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw CaseError(path, "", "", "cannot open the case file: no such file");
  if (fs::is_directory(path, ec))
    throw CaseError(path, "", "", "cannot open the case file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CaseError(path, "", "",
                    std::string("cannot read the case file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw CaseError(path, "", "", "cannot read the case file: read error");
  return load(text.str(), path, fs::path(path).parent_path(), overrides, registries);
}

CaseSpec load_case_from_string(const std::string& yaml_text, const std::string& file,
                               const std::vector<Override>& overrides,
                               const Registries& registries) {
  return load(yaml_text, file, fs::path(file).parent_path(), overrides, registries);
}

std::string describe_schema() {
  return schema::describe(nullptr);
}
std::string describe_schema(const Registries& registries) {
  return schema::describe(&registries);
}

model::Material material_of_region(const CaseSpec& spec, int region) {
  if (region == 0) return spec.material;
  const int n_inclusions = static_cast<int>(spec.inclusions.size());
  if (region < 0 || region > n_inclusions + static_cast<int>(spec.regions.size()))
    throw CaseError(spec.file, "inclusions", std::to_string(spec.inclusions.size()) + " given",
                    "the mesh has region " + std::to_string(region) +
                        "; valid regions: 0 (the matrix) to the number of inclusions and regions");
  model::Material m = spec.material;
  if (region <= n_inclusions) {
    const Inclusion& inc = spec.inclusions[region - 1];
    m.youngs_modulus = inc.youngs_modulus;
    if (inc.has_poissons_ratio) m.poissons_ratio = inc.poissons_ratio;
    if (inc.has_density) m.density = inc.density;
    return m;
  }
  const RegionMaterial& r = spec.regions[region - n_inclusions - 1];
  m.youngs_modulus = r.youngs_modulus;
  if (r.has_poissons_ratio) m.poissons_ratio = r.poissons_ratio;
  if (r.has_density) m.density = r.density;
  return m;
}

std::vector<model::Material> region_materials(const CaseSpec& spec) {
  std::vector<model::Material> m;
  const int n = static_cast<int>(spec.inclusions.size() + spec.regions.size());
  for (int r = 0; r <= n; ++r)
    m.push_back(material_of_region(spec, r));
  return m;
}

} // namespace psm::cases
