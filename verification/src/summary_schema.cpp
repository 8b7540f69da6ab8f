#include "verification/src/summary_schema.h"

#include "verification/src/checks.h"
#include "verification/src/yaml_file.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

namespace psm::verification {

namespace {

const std::vector<std::string> kTypes = {"string", "number", "integer", "boolean", "null"};
const std::vector<std::string> kAnnotations = {"title", "description", "unit", "$comment"};

[[noreturn]] void bad(const std::string& file, const std::string& where,
                      const std::string& problem) {
  throw std::runtime_error(file + ": " + where + ": " + problem);
}

void only_keys(const YAML::Node& n, std::vector<std::string> valid, const std::string& file,
               const std::string& where) {
  valid.insert(valid.end(), kAnnotations.begin(), kAnnotations.end());
  std::vector<std::string> keys;
  for (const auto& kv : n)
    keys.push_back(kv.first.Scalar());
  std::string message;
  if (const std::string k = unknown_key(keys, valid, &message); !k.empty())
    bad(file, where + k, "keyword not implemented by the validator: " + message);
}

std::vector<std::string> names(const YAML::Node& n, const std::string& file,
                               const std::string& where) {
  std::vector<std::string> out;
  if (n.IsScalar()) return {n.Scalar()};
  if (!n.IsSequence()) bad(file, where, "must be a name or a list of names");
  for (const auto& x : n) {
    if (!x.IsScalar()) bad(file, where, "must be a list of names");
    out.push_back(x.Scalar());
  }
  return out;
}

ValueSchema value_schema(const YAML::Node& n, const std::string& file, const std::string& where) {
  if (!n.IsMap()) bad(file, where, "must be a schema (an object)");
  only_keys(n, {"type", "enum", "minimum"}, file, where + ".");
  ValueSchema v;
  if (n["type"]) v.types = names(n["type"], file, where + ".type");
  for (const std::string& t : v.types)
    if (std::find(kTypes.begin(), kTypes.end(), t) == kTypes.end())
      bad(file, where + ".type", "'" + t + "' is not a type of a flat summary");
  if (n["enum"]) v.enumeration = names(n["enum"], file, where + ".enum");
  if (n["minimum"]) {
    v.minimum = parse_number(n["minimum"].Scalar());
    if (!v.minimum) bad(file, where + ".minimum", "'" + n["minimum"].Scalar() + "' not a number");
  }
  if (n["unit"]) v.unit = n["unit"].Scalar();
  return v;
}

std::string type_name(const JsonScalar& v) {
  switch (v.type) {
  case JsonScalar::Type::string:
    return "string";
  case JsonScalar::Type::number:
    return "number";
  case JsonScalar::Type::boolean:
    return "boolean";
  case JsonScalar::Type::null:
    return "null";
  }
  return "?";
}

bool has_type(const JsonScalar& v, const std::string& t) {
  if (t == "integer") {
    if (v.type != JsonScalar::Type::number) return false;
    const std::optional<double> x = parse_number(v.text);
    return x && std::isfinite(*x) && std::floor(*x) == *x;
  }
  return type_name(v) == t;
}

std::string shown(const JsonScalar& v) {
  return v.type == JsonScalar::Type::string ? "\"" + v.text + "\"" : v.text;
}

void check_value(const std::string& key, const JsonScalar& v, const ValueSchema& s,
                 std::vector<std::string>& out) {
  if (!s.types.empty() && std::none_of(s.types.begin(), s.types.end(),
                                       [&](const std::string& t) { return has_type(v, t); })) {
    std::string list;
    for (const std::string& t : s.types)
      list += (list.empty() ? "" : " or ") + t;
    out.push_back("key '" + key + "': expected " + list + ", got " + type_name(v) + " " + shown(v));
    return;
  }
  if (!s.enumeration.empty() &&
      std::find(s.enumeration.begin(), s.enumeration.end(), v.text) == s.enumeration.end()) {
    std::string list;
    for (const std::string& e : s.enumeration)
      list += (list.empty() ? "" : ", ") + e;
    out.push_back("key '" + key + "': " + shown(v) + " is not one of " + list);
  }
  if (s.minimum && v.type == JsonScalar::Type::number) {
    const std::optional<double> x = parse_number(v.text);
    if (x && *x < *s.minimum)
      out.push_back("key '" + key + "': " + v.text + " is below the minimum " +
                    std::to_string(*s.minimum));
  }
}

} // namespace

std::map<std::string, JsonScalar> read_typed_summary(const std::string& path) {
  const YAML::Node n = load_file(path); // JSON is YAML; a quoted scalar has the tag "!"
  if (!n.IsMap()) throw std::runtime_error(path + ": not a flat JSON object");
  std::map<std::string, JsonScalar> out;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    if (!kv.second.IsScalar() && !kv.second.IsNull())
      throw std::runtime_error(path + ": key '" + key +
                               "': not a single value (the summary is a "
                               "flat object)");
    JsonScalar v;
    v.text = kv.second.IsNull() ? "null" : kv.second.Scalar();
    if (kv.second.IsNull())
      v.type = JsonScalar::Type::null;
    else if (kv.second.Tag() == "!")
      v.type = JsonScalar::Type::string;
    else if (v.text == "true" || v.text == "false")
      v.type = JsonScalar::Type::boolean;
    else if (parse_number(v.text))
      v.type = JsonScalar::Type::number;
    else
      throw std::runtime_error(path + ": key '" + key + "': '" + v.text +
                               "' is not a JSON value (a string must be quoted)");
    out[key] = v;
  }
  return out;
}

SummarySchema load_summary_schema(const std::string& path) {
  const YAML::Node n = load_file(path);
  if (!n.IsMap()) bad(path, "(top)", "a schema is an object");
  only_keys(n, {"$schema", "$id", "type", "required", "properties", "additionalProperties"}, path,
            "");
  if (!n["type"] || n["type"].Scalar() != "object") bad(path, "type", "must be \"object\"");
  SummarySchema s;
  s.file = path;
  if (n["required"]) s.required = names(n["required"], path, "required");
  if (n["properties"]) {
    if (!n["properties"].IsMap()) bad(path, "properties", "must be an object");
    for (const auto& kv : n["properties"])
      s.properties[kv.first.Scalar()] =
          value_schema(kv.second, path, "properties." + kv.first.Scalar());
  }
  if (n["additionalProperties"])
    s.additional = value_schema(n["additionalProperties"], path, "additionalProperties");
  for (const std::string& r : s.required)
    if (!s.properties.count(r)) bad(path, "required", "'" + r + "' has no entry in properties");
  return s;
}

std::vector<std::string> validate_summary(const SummarySchema& schema,
                                          const std::map<std::string, JsonScalar>& summary) {
  std::vector<std::string> out;
  for (const std::string& r : schema.required)
    if (!summary.count(r)) out.push_back("missing required key '" + r + "'");
  for (const auto& [key, value] : summary) {
    const auto it = schema.properties.find(key);
    if (it != schema.properties.end())
      check_value(key, value, it->second, out);
    else if (schema.additional)
      check_value(key, value, *schema.additional, out);
  }
  return out;
}

} // namespace psm::verification
