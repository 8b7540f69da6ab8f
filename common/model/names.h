#pragma once
// The name table of an enumeration: the one place its names are spelled. An enumeration E
// declares `constexpr std::array<std::pair<E, std::string_view>, N> names_of(E)` beside it (found
// by argument-dependent lookup); the case schema lists and checks the names from the table, the
// loader converts a name once, and results write name_of(value) back.
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace psm::model {

/// The name of `value` in its table. Throws std::logic_error for a value the table lacks.
template <class E> std::string_view name_of(E value) {
  for (const auto& [v, name] : names_of(E{}))
    if (v == value) return name;
  throw std::logic_error("an enumerator without a name in its table");
}

/// The value named `name`; nullopt when the table has no such name.
template <class E> std::optional<E> from_name(std::string_view name) {
  for (const auto& [v, n] : names_of(E{}))
    if (n == name) return v;
  return std::nullopt;
}

/// Every name of the table, in table order.
template <class E> std::vector<std::string> all_names() {
  std::vector<std::string> out;
  for (const auto& entry : names_of(E{}))
    out.emplace_back(entry.second);
  return out;
}

/// The value named `name`. Throws std::invalid_argument naming `what`, the name and the valid
/// names when the table has no such name.
template <class E> E parse_name(std::string_view name, std::string_view what) {
  if (const std::optional<E> v = from_name<E>(name)) return *v;
  std::string valid;
  for (const auto& entry : names_of(E{}))
    valid += (valid.empty() ? "" : ", ") + std::string(entry.second);
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(name) +
                              "' (valid: " + valid + ")");
}

} // namespace psm::model
