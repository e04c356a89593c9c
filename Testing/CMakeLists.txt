# Tests: GoogleTest programs run through CTest.
include(GoogleTest)

# Real scans live beside the project (../shared/data); tests skip where it is absent.
get_filename_component(DSCSEG_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_subdirectory(Unit)
if(DSCSEG_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
