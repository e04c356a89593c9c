// The programs' version (--version, the Slicer XML <version>): the project's, from CMake.
#pragma once

namespace dsc::cli {

inline constexpr const char* kVersion = DSCSEG_VERSION;

}  // namespace dsc::cli
