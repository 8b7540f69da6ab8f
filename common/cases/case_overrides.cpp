// Overrides (--set key=value and sweep values): parsed, and applied to the raw YAML tree before
// it is validated, so that an override is checked exactly like the file.
#include "common/cases/case_loader.h"
#include "common/cases/schema.h"

#include <vector>

namespace psm::cases {
namespace loader {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r\n");
  return s.substr(begin, end - begin + 1);
}

bool starts_with_key(const std::string& key, const std::string& prefix) {
  return key.size() > prefix.size() && key.compare(0, prefix.size(), prefix) == 0 &&
         key[prefix.size()] == '.';
}

std::string override_source(const std::string& file, const Override& o) {
  return file + " (--set " + o.key + "=" + o.value + ")";
}

namespace {

/// Sets the value at parts[i..] below `node`, creating declared maps that are absent.
template <class Fail>
void set_at(YAML::Node node, const std::vector<std::string>& parts, std::size_t i,
            const YAML::Node& value, const std::string& path, const Fail& fail) {
  const std::string& part = parts[i];
  const std::string here = path.empty() ? part : path + "." + part;
  const bool last = i + 1 == parts.size();
  if (node.IsSequence()) {
    const std::size_t index = std::stoul(part); // resolve() checked it is an index
    if (index >= node.size())
      fail("index " + part + " is past the end of " + path + " (" + std::to_string(node.size()) +
           (node.size() == 1 ? " item)" : " items)"));
    if (last) {
      node[index] = value;
      return;
    }
    set_at(node[index], parts, i + 1, value, here, fail);
    return;
  }
  if (!node.IsMap()) fail(path + " = " + schema::as_written(node) + " is not a map or a list");
  if (last) {
    node[part] = value;
    return;
  }
  const YAML::Node child = static_cast<const YAML::Node&>(node)[part];
  if (!child.IsDefined() || child.IsNull()) {
    if (schema::is_index(parts[i + 1]))
      fail("index " + parts[i + 1] + " is past the end of " + here + " (0 items)");
    node[part] = YAML::Node(YAML::NodeType::Map);
  }
  set_at(node[part], parts, i + 1, value, here, fail);
}

} // namespace

void apply_override(YAML::Node root, const Override& o, const std::string& file) {
  const auto fail = [&](const std::string& problem) {
    throw CaseError(override_source(file, o), o.key, o.value, problem);
  };
  const auto parts = schema::split(o.key, '.');
  for (const auto& part : parts)
    if (part.empty()) fail("empty component in the dotted key");
  std::string problem;
  if (!schema::resolve(parts, problem)) fail(problem);
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    fail("YAML syntax error in the value at column " + std::to_string(e.mark.column + 1) + ": " +
         e.msg);
  }
  set_at(root, parts, 0, value, "", fail);
}

std::string written(const YAML::Node& raw, const std::string& key) {
  YAML::Node node = raw; // a handle: reset() below rebinds it, raw is not modified
  for (const auto& part : schema::split(key, '.')) {
    const YAML::Node next = node.IsSequence()
                                ? static_cast<const YAML::Node&>(node)[std::stoul(part)]
                            : node.IsMap() ? static_cast<const YAML::Node&>(node)[part]
                                           : YAML::Node();
    if (!next.IsDefined()) return "";
    node.reset(next);
  }
  return schema::as_written(node);
}

} // namespace loader

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos)
    throw CaseError("--set", "", "",
                    "'" + text + "' is not key=value (e.g. material.poissons_ratio=0.3)");
  Override o{loader::trim(text.substr(0, eq)), loader::trim(text.substr(eq + 1))};
  if (o.key.empty())
    throw CaseError("--set", "", "",
                    "'" + text +
                        "' has an empty key: expected key=value (e.g. "
                        "material.poissons_ratio=0.3)");
  for (const auto& part : schema::split(o.key, '.'))
    if (part.empty()) throw CaseError("--set", o.key, o.value, "empty component in the dotted key");
  return o;
}

} // namespace psm::cases
