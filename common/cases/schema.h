#pragma once
// Private to psm_cases: the declaration of every case key (schema.cpp, in the style of deal.II's
// ParameterHandler) and the generic walk that checks a YAML tree against it.
#include "common/cases/case_spec.h"
#include "common/model/names.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace psm::cases::schema {

enum class Type {
  real,        ///< a finite number
  integer,     ///< a whole number
  boolean,     ///< true | false
  string,      ///< any scalar
  enumeration, ///< one of a list of names
  map,         ///< keys of its own (children)
  list,        ///< a list of maps, each with the keys `children`
  real_list,   ///< exactly n_items numbers (children[0] describes each)
  point_list,  ///< at least n_items lists of 2 numbers (children[0], a real_list, each)
  sweeps,      ///< a list of maps: dotted key -> list of values
  expression,  ///< a finite number (min, max apply) or an expression of `variables` and the
               ///< case's constants (case_expressions.cpp compiles it)
  named_values ///< a map of free names (identifiers) to values described by children[0]
};

/// Where an enumeration's valid names come from: the registry itself, never a copy.
enum class Names { fixed, calibrations, force_kernels, distributions };

struct Bound {
  double value = 0.0;
  bool open = false; ///< open: the bound itself is excluded
};

struct Key {
  std::string name;
  Type type = Type::string;
  std::string help;
  std::optional<std::string> default_value; ///< canonical text; none: required or optional
  bool required = false;
  std::optional<Bound> min, max;
  std::string range_note; ///< replaces the generated range in describe (cross-field ranges)
  Names names_from = Names::fixed;
  std::vector<std::string> names;     ///< enumeration, Names::fixed
  bool non_empty = false;             ///< string: "" is an error
  std::size_t n_items = 0;            ///< real_list: exact length; list: minimum length
  std::vector<std::string> variables; ///< expression: the variables it may use (x, y)
  /// Conditional presence: required when the sibling `when_key` has one of `when_values`; with
  /// only_when, also forbidden otherwise.
  std::string when_key;
  std::vector<std::string> when_values;
  bool only_when = false;
  bool when_required = true; ///< false: allowed only when the condition holds, never required
  std::vector<Key> children;
};

inline Key make_key(std::string name, Type type, std::string help) {
  Key k;
  k.name = std::move(name);
  k.type = type;
  k.help = std::move(help);
  return k;
}

// Declaring keys (schema.cpp): bounds, keys with a default from the case_spec.h structs.
Bound above(double v);    ///< > v
Bound at_least(double v); ///< >= v
Bound below(double v);    ///< < v
Bound at_most(double v);  ///< <= v
Key real_key(std::string name, double def, std::string help, std::optional<Bound> min = {},
             std::optional<Bound> max = {});
Key int_key(std::string name, long long def, std::string help, std::optional<Bound> min = {},
            std::optional<Bound> max = {});
Key bool_key(std::string name, bool def, std::string help);
Key string_key(std::string name, std::string def, std::string help);
Key enum_key(std::string name, std::string def, std::vector<std::string> names, std::string help,
             Names from = Names::fixed);
/// An enumeration whose names are E's name table (common/model/names.h), default `def`.
template <class E> Key enum_key(std::string name, E def, std::string help) {
  return enum_key(std::move(name), std::string(model::name_of(def)), model::all_names<E>(),
                  std::move(help));
}
Key map_key(std::string name, std::string help, std::vector<Key> children);
Key required(Key k);
/// Required when the sibling `sibling` has one of `values`; with only, also forbidden otherwise.
Key when(Key k, std::string sibling, std::vector<std::string> values, bool only = false);
Key real_pair(std::string name, std::string help);
/// A number or an expression of `variables` and the case's constants.
Key expression_key(std::string name, std::string help, std::vector<std::string> variables);
/// An optional number without a default (present or absent), e.g. a boundary condition's ux.
Key optional_real(std::string name, std::string help, std::optional<Bound> min = {},
                  std::optional<Bound> max = {});

// The scene's keys (schema_scene.cpp).
Key geometry_key();
Key boundary_conditions_key();
Key loads_key();
Key probes_key();
Key constants_key();
Key exact_key();

/// The whole case: a map whose children are the top-level keys.
const Key& root();

struct Context {
  std::string file; ///< the file part of every message
  const Registries* registries = nullptr;
};

/// Checks `in` (the whole case, a map) against the schema and returns the normalised tree:
/// every declared key that has a default is present, every value is in canonical text (shortest
/// round-trip form for numbers). Throws CaseError naming ctx.file.
YAML::Node validate(const YAML::Node& in, const Context& ctx);

/// The key a dotted path names ("loads.0.traction"; list items by index). Returns nullptr and
/// sets `problem` (with the valid keys and a suggestion) when the path is not declared.
const Key* resolve(const std::vector<std::string>& parts, std::string& problem);

/// The valid names of an enumeration; empty means unchecked (no calibration registry given).
std::vector<std::string> valid_names(const Key& key, const Registries* registries);

/// A key's numeric range as text: "> 0", ">= 1", "in [0, 1)"; "" when unbounded.
std::string range_text(const Key& key);

/// Resolves the named constants (E, nu, then `constants` in order) and compiles every
/// expression of the normalised tree with its key's variables; checks the rules of `exact:`.
/// Returns the constants' values. Throws CaseError naming the key and the expression.
std::vector<std::pair<std::string, double>> check_expressions(const YAML::Node& normalised,
                                                              const std::string& file);

/// The normalised tree as YAML, keys in schema order, numbers at full precision.
std::string emit(const YAML::Node& normalised);

/// The Markdown table of every key; calibration names listed when `registries` is given.
std::string describe(const Registries* registries);

// Helpers shared with case_spec.cpp.
std::string as_written(const YAML::Node& node); ///< a scalar as written, else flow YAML
std::string format_double(double v);            ///< shortest text that reads back exactly
std::optional<double> parse_double(std::string_view text); ///< also .inf/.nan; nullopt if none
std::string join(const std::vector<std::string>& items, std::string_view sep = ", ");
/// " did you mean 'x'?" for the closest candidate within edit distance 2, else "".
std::string suggestion(std::string_view name, const std::vector<std::string>& candidates);
std::vector<std::string> split(const std::string& text, char sep);
bool is_index(std::string_view s);

} // namespace psm::cases::schema
