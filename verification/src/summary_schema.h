#pragma once
// The summary contract (docs/summary.schema.json, docs/solver-contract.md): a JSON Schema, draft
// 2020-12 in form, of the flat object every solver writes as summary.json, and a validator for the
// part of JSON Schema that the file uses: `type` (one name or a list), `required`, `properties`,
// `additionalProperties` (a schema), `enum`, `minimum`, and the annotations `title`,
// `description`, `unit`, `$schema`, `$id`, `$comment`. A keyword outside that set is an error
// when the schema is loaded, so that nothing in the file is silently not checked. (No C++ JSON
// Schema validator is packaged in Debian 12; this one covers exactly what the file uses.)
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace psm::verification {

/// A JSON value of a flat summary: its JSON type and its text.
struct JsonScalar {
  enum class Type { string, number, boolean, null };
  Type type = Type::string;
  std::string text;
};
/// summary.json read with the JSON type of each value (a string is quoted, a number is not).
/// Throws std::runtime_error naming the file when it is not a flat JSON object.
std::map<std::string, JsonScalar> read_typed_summary(const std::string& path);

struct ValueSchema {
  std::vector<std::string> types; ///< of string, number, integer, boolean, null; empty: any
  std::vector<std::string> enumeration;
  std::optional<double> minimum;
  std::string unit;
};

struct SummarySchema {
  std::string file;
  std::vector<std::string> required;
  std::map<std::string, ValueSchema> properties;
  std::optional<ValueSchema> additional; ///< additionalProperties; none: anything goes
};
/// Throws std::runtime_error naming the file and the keyword for a schema that does not parse
/// or uses a keyword the validator does not implement.
SummarySchema load_summary_schema(const std::string& path);

/// The violations, one line each naming the key ("missing required key 'build'", "key
/// 'n_particles': expected integer, got string \"12\""); empty when the summary validates.
std::vector<std::string> validate_summary(const SummarySchema& schema,
                                          const std::map<std::string, JsonScalar>& summary);

} // namespace psm::verification
