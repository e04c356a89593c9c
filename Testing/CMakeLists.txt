# Tests: GoogleTest programs run through CTest.
include(GoogleTest)

# Real scans live beside the project (../shared/data); tests skip where it is absent.
get_filename_component(DSCSEG_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

# Helpers shared by the tests and the benchmark programs (header-only, no GoogleTest).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/Support)

add_subdirectory(Unit)
add_subdirectory(Fuzz)
if(NOT DSCSEG_SANITIZE)  # an external project cannot link the instrumented libraries plainly
  add_subdirectory(External)
endif()
if(DSCSEG_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
