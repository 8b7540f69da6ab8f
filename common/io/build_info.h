#pragma once
// The build identity every summary records (`build`): the commit (refreshed at build time; "+dirty"
// with uncommitted changes), the compiler and its version, the optimisation flags.
#include <string>

namespace psm::io {

std::string build_identity();

} // namespace psm::io
