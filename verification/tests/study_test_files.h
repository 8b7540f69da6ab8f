#pragma once
// For the tests of studies files: a studies file written to a temporary path, and the loader's
// error for a text (empty if it loads).
#include "verification/src/studies.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace psm::verification::testing {

/// Writes `text` to the temporary file `name` (made unique to this process: CTest runs the
/// tests of one file as parallel processes) and returns its path.
inline std::string write_temp(const std::string& text,
                              const std::string& name = "psm_verify_test_studies.yaml") {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

/// What load_studies says of `text` (written to `name`), "" if it loads.
inline std::string load_error(const std::string& text,
                              const std::string& name = "psm_verify_test_studies.yaml") {
  try {
    load_studies(write_temp(text, name));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

} // namespace psm::verification::testing
