#include "common/io/build_info.h"

#include <sstream>

#include "psm_build_info.h"  // PSM_GIT_COMMIT, generated at build time (cmake/build_info.cmake)
#ifndef PSM_CXX_FLAGS
#define PSM_CXX_FLAGS ""
#endif

namespace psm::io {

std::string build_identity() {
  std::ostringstream s;
#if defined(__clang__)
  s << "commit " << PSM_GIT_COMMIT << ", clang " << __clang_version__;
#elif defined(__GNUC__)
  s << "commit " << PSM_GIT_COMMIT << ", g++ " << __VERSION__;
#else
  s << "commit " << PSM_GIT_COMMIT << ", an unknown compiler";
#endif
  s << ", flags '" << PSM_CXX_FLAGS << "'";
  return s.str();
}

}  // namespace psm::io
