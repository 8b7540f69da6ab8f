#pragma once
// Reading the harness's YAML files (checks, studies, baselines, the solver registry, the summary
// schema), with messages that name the file.
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

namespace psm::verification {

/// The YAML (or JSON) file `path`. Throws std::runtime_error naming the file: unreadable, not
/// YAML.
inline YAML::Node load_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot be read (no such file, or not a file)");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

/// The top-level list `list` of the YAML file `path`, every item a map. Throws
/// std::runtime_error naming the file: unreadable, not YAML, no such list, an item not a map.
inline YAML::Node load_list(const std::string& path, const std::string& list) {
  const YAML::Node root = load_file(path);
  if (!root.IsMap() || !root[list] || !root[list].IsSequence())
    throw std::runtime_error(path + ": needs a list '" + list + "'");
  for (const auto& n : root[list])
    if (!n.IsMap()) throw std::runtime_error(path + ": every item of '" + list + "' must be a map");
  return root[list];
}

} // namespace psm::verification
