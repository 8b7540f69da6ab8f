// The variants of a case: one override list per point of each sweep.
#include "common/cases/case_spec.h"

#include <algorithm>
#include <string>
#include <vector>

namespace psm::cases {

std::vector<Variant> expand_sweeps(const CaseSpec& spec) {
  if (spec.sweeps.empty()) return {Variant{"base", {}}};
  std::vector<Variant> variants;
  for (const auto& sweep : spec.sweeps) {
    std::size_t n_variants = 1;
    for (const auto& axis : sweep.axes)
      n_variants *= axis.second.size();
    // An axis is labelled by its key's last component, or by the whole dotted key where two
    // axes of the sweep end in the same component (loads.0.traction, loads.1.traction).
    std::vector<std::string> label;
    for (const auto& axis : sweep.axes) {
      const auto dot = axis.first.rfind('.');
      label.push_back(dot == std::string::npos ? axis.first : axis.first.substr(dot + 1));
    }
    std::vector<std::string> unique = label;
    for (std::size_t a = 0; a < label.size(); ++a)
      if (std::count(label.begin(), label.end(), label[a]) > 1) unique[a] = sweep.axes[a].first;
    label = unique;
    for (std::size_t v = 0; v < n_variants; ++v) {
      std::vector<std::size_t> digit(sweep.axes.size());
      std::size_t rest = v;
      for (std::size_t a = sweep.axes.size(); a-- > 0;) { // last axis fastest
        digit[a] = rest % sweep.axes[a].second.size();
        rest /= sweep.axes[a].second.size();
      }
      Variant variant;
      for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
        const auto& [key, values] = sweep.axes[a];
        const std::string& value = values[digit[a]];
        variant.id += (a > 0 ? "," : "") + label[a] + "=" + value;
        variant.overrides.push_back(Override{key, value});
      }
      variants.push_back(std::move(variant));
    }
  }
  // Two sweeps may give the same id (the same overrides): the later one says which sweep it is.
  for (std::size_t v = 0, sweep = 0, end = 0; v < variants.size(); ++v) {
    while (v >= end) {
      std::size_t product = 1;
      for (const auto& axis : spec.sweeps[sweep].axes)
        product *= axis.second.size();
      end += product, ++sweep;
    }
    for (std::size_t w = 0; w < v; ++w)
      if (variants[w].id == variants[v].id) {
        variants[v].id += ",sweep=" + std::to_string(sweep - 1);
        break;
      }
  }
  return variants;
}

} // namespace psm::cases
