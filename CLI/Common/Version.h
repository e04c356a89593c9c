// The programs' version (--version, the Slicer XML <version>): the project's.
#pragma once

#include "dsc/Version.h"

namespace dsc::cli {

inline constexpr const char* kVersion = dsc::kVersion;

}  // namespace dsc::cli
