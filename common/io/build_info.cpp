#include "common/io/build_info.h"

#include "psm_build_info.h" // PSM_GIT_COMMIT, generated at build time (cmake/build_info.cmake)

#include <sstream>
#ifndef PSM_CXX_FLAGS
#define PSM_CXX_FLAGS ""
#endif
#ifndef PSM_COMPILER // CMake's compiler id and version (common/CMakeLists.txt)
#define PSM_COMPILER "an unknown compiler"
#endif

namespace psm::io {

std::string build_identity() {
  std::ostringstream s;
  s << "commit " << PSM_GIT_COMMIT << ", " << PSM_COMPILER << ", flags '" << PSM_CXX_FLAGS << "'";
  return s.str();
}

} // namespace psm::io
