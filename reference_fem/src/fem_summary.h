#pragma once
// The FEM run's summary: ordered key/value pairs written as flat JSON (summary.json), with the
// keys of the particle solver's summary (solver/src/summary.h) wherever the quantity is the same,
// so that the harness can put the two side by side. No deal.II here.
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace psm::fem {

class Summary {
public:
  using Value = std::variant<double, long, bool, std::string>;
  void set(const std::string& key, Value v);
  const Value* find(const std::string& key) const;
  double number(const std::string& key) const; ///< throws if absent or not a number
  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }
  std::string to_json() const;
  static std::string format(const Value& v); ///< a value as one short cell of text

private:
  std::vector<std::pair<std::string, Value>> entries_;
};

} // namespace psm::fem
