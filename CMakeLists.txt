# DSCSeg: multi-phase segmentation of volumes into labelled tetrahedral meshes.
cmake_minimum_required(VERSION 3.16)
# C is enabled because ITK's FindHDF5 needs it.
project(DSCSeg VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(DSCSEG_BUILD_TESTING "Build the GoogleTest suite" ON)
option(DSCSEG_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(DSCSEG_PARANOID "Run the full mesh validator inside the engine after every operation (slow)" OFF)

include(cmake/DSCSegWarnings.cmake)

# The engine needs only Eigen; everything ITK/VTK lives in the modules that face the outside.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_subdirectory(Modules)
add_subdirectory(CLI)

if(DSCSEG_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(Testing)
endif()
