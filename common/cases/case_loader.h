#pragma once
// Private to psm_cases: the steps of the case loader (case_spec.cpp runs them in order): the text
// check and parse (case_text.cpp), the overrides applied to the YAML tree (case_overrides.cpp),
// the cross-field checks (case_cross_checks.cpp) and the readers that fill a CaseSpec from the
// validated tree (case_readers.cpp).
#include "common/cases/case_spec.h"
#include "common/model/names.h"

#include <filesystem>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace psm::cases::loader {

struct Source {
  std::string file;
  std::filesystem::path dir; ///< relative mesh files are resolved against it
  const Registries* registries;
};

/// Refuses what is not a small UTF-8 YAML text yaml-cpp can read safely. Throws CaseError.
void check_text(const std::string& text, const std::string& file);
/// check_text, then the one YAML document, a map. Throws CaseError.
YAML::Node parse_text(const std::string& text, const std::string& file);

std::string trim(const std::string& s);
/// key is prefix followed by a dot and more.
bool starts_with_key(const std::string& key, const std::string& prefix);
/// The file part of a message caused by an override: "file (--set k=v)".
std::string override_source(const std::string& file, const Override& o);
/// Applies one override to the raw tree; errors name the override.
void apply_override(YAML::Node root, const Override& o, const std::string& file);
/// The value at a dotted path of the raw tree, as written ("" when absent).
std::string written(const YAML::Node& raw, const std::string& key);

/// The checks that involve more than one key. May resolve geometry.mesh_file in `norm`.
void check_cross(YAML::Node norm, const YAML::Node& raw, const Source& src);

// Scalars of the validated tree.
double number(const YAML::Node& n);
long long whole(const YAML::Node& n);
bool flag(const YAML::Node& n);
/// The enumerator a validated name stands for (the schema checked it against E's table).
template <class E> E enumerated(const YAML::Node& n) {
  return model::parse_name<E>(n.Scalar(), "name");
}

/// The CaseSpec of a validated, normalised tree (every key present with its default).
CaseSpec fill(const YAML::Node& n);

} // namespace psm::cases::loader
