// libFuzzer target for the case loader: any text must either load or be rejected with a
// CaseError; anything else (a crash, another exception, a sanitizer report) is a bug.
//   scripts/fuzz.sh [SECONDS]     (builds with clang in build-fuzz/, seeds with cases/*.yaml)
#include "common/cases/case_spec.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  static const psm::cases::Registries registries{{"exact", "paper", "paper-fit8"},
                                                 {"auto", "element", "springs", "cst"}};
  try {
    const psm::cases::CaseSpec spec =
        psm::cases::load_case_from_string(text, "fuzz.yaml", {}, registries);
    (void)psm::cases::expand_sweeps(spec);
  } catch (const psm::cases::CaseError& e) {
    if (std::string(e.what()).find("fuzz.yaml") == std::string::npos) {
      std::fprintf(stderr, "CaseError without the file name: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}
