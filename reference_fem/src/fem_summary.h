#pragma once
// The FEM run's summary is the shared one (common/io/summary.h): the same flat JSON and the same
// keys as the particle solver's wherever the quantity is the same. No deal.II here.
#include "common/io/summary.h"

namespace psm::fem {
using Summary = io::Summary;
}  // namespace psm::fem
