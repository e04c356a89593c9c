# dsccommon: what every module shares: typed errors, one-line messages and atomic file
# output (write to a temporary name, rename when complete).
add_library(dsccommon src/StagedFile.cxx)
target_include_directories(dsccommon PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
dscseg_warnings(dsccommon)
