// The phase-count check every baseline makes before any work (internal to dscbaselines).
#pragma once

#include <string>

#include "dsc/Error.h"

namespace dsc::baselines::detail {

// Labels are unsigned char, and one class is no segmentation: N in [2, 255].
inline void requirePhaseCount(int phases) {
  if (phases < 2 || phases > 255) {
    throw ParameterError("phases must be in [2, 255], got " + std::to_string(phases));
  }
}

}  // namespace dsc::baselines::detail
