#pragma once
// The case loader's tests: a valid base case text, one change at a time, and the checks of the
// errors it gives (test_case_loader.cpp, test_case_files.cpp).
#include "common/cases/case_spec.h"

#include <initializer_list>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace psm::cases::testing {

inline const Registries& registries() {
  static const Registries r{{"exact", "paper", "paper-fit8"},
                            {"auto", "element", "springs", "cst"}};
  return r;
}

inline const std::string file = "cases/t.yaml";

// A valid case; each error test makes one change to it.
inline const std::string base = R"(case: t
description: a small test case
geometry:
  type: rectangle
  width: 0.1
  height: 0.2
particles:
  distribution: hex
  spacing: 0.005
  seed: 1
material:
  density: 2500
  youngs_modulus: 38e9
  poissons_ratio: 0.23
  plane_state: plane-strain
model:
  calibration: exact
boundary_conditions:
  - on: bottom
    uy: 0
  - on: bottom-left
    ux: 0
loads:
  - on: top
    traction: [0, -1.0e6]
solver:
  method: auto
  threads: 0
  explicit:
    damping: local
    damping_coefficient: 0.7
    time_step_safety: 0.9
    time_step: 0
    max_steps: 1000
    tolerance: 1e-9
    check_interval: 100
outputs:
  fields: true
)";

/// The base text with the first `from` replaced by `to`.
inline std::string changed(const std::string& from, const std::string& to) {
  std::string text = base;
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "'" << from << "' is not in the base text";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  return text;
}

inline CaseSpec load(const std::string& text, const std::vector<Override>& overrides = {}) {
  return load_case_from_string(text, file, overrides, registries());
}

/// The error loading `text` gives; a test failure when it gives none.
inline CaseError error_of(const std::string& text, const std::vector<Override>& overrides = {}) {
  try {
    load(text, overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "no CaseError for:\n" << text;
  return CaseError("", "", "", "");
}

inline void expect_parts(const CaseError& e, std::initializer_list<std::string> parts) {
  const std::string what = e.what();
  for (const auto& p : parts)
    EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' not in: " << what;
}

/// The message of a file error: file, "key = value", and the expected parts.
inline void expect_error(const std::string& text, const std::string& key, const std::string& value,
                         std::initializer_list<std::string> parts) {
  const CaseError e = error_of(text);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.key(), key);
  EXPECT_EQ(e.value(), value);
  const std::string head = file + ": " + key + (value.empty() ? "" : " = " + value) + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(head, 0), 0u) << e.what();
  expect_parts(e, parts);
}

} // namespace psm::cases::testing
