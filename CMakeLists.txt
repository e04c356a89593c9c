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

set(DSCSEG_SANITIZE "" CACHE STRING "Sanitizers for the whole tree, e.g. address,undefined (a checking build, not for use)")
if(DSCSEG_SANITIZE)
  # Every error is fatal, so a test that trips one fails.
  add_compile_options(-fsanitize=${DSCSEG_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DSCSEG_SANITIZE})
endif()
# Fuzzing (Testing/Fuzz). With clang: libFuzzer's own edge coverage; Debian's ITK headers
# accept only GCC, though, so there only the engine's target builds. With GCC (both
# targets): GCC's comparison hooks (trace-cmp) feed clang's libFuzzer runtime (Debian:
# libclang-rt-14-dev), run with -use_value_profile=1; GCC's edge hook (trace-pc) is one
# that libFuzzer no longer takes.
option(DSCSEG_BUILD_FUZZERS "Build the libFuzzer targets" OFF)
if(DSCSEG_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)
    set(DSCSEG_LIBFUZZER -fsanitize=fuzzer)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    file(GLOB DSCSEG_LIBFUZZER_CANDIDATES /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
    list(SORT DSCSEG_LIBFUZZER_CANDIDATES)
    list(REVERSE DSCSEG_LIBFUZZER_CANDIDATES)
    list(GET DSCSEG_LIBFUZZER_CANDIDATES 0 DSCSEG_LIBFUZZER)
    if(NOT DSCSEG_LIBFUZZER)
      message(FATAL_ERROR "DSCSEG_BUILD_FUZZERS with GCC needs libclang_rt.fuzzer (Debian: libclang-rt-14-dev)")
    endif()
    add_compile_options(-fsanitize-coverage=trace-cmp)
  else()
    message(FATAL_ERROR "DSCSEG_BUILD_FUZZERS needs GCC or clang")
  endif()
  message(STATUS "Fuzzing runtime: ${DSCSEG_LIBFUZZER}")
endif()

include(cmake/DSCSegWarnings.cmake)

# The engine needs only Eigen; everything ITK/VTK lives in the modules that face the outside.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# ITK: image input/output (Modules/IO) and, in the tests, the reference Otsu calculator.
# ITK_USE_FILE is not included here: Modules/IO registers its IO factories explicitly.
set(DSCSEG_ITK_COMPONENTS
  ITKCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta ITKIOTIFF ITKIOGDCM
  ITKStatistics ITKThresholding)
find_package(ITK 5.2 REQUIRED COMPONENTS ${DSCSEG_ITK_COMPONENTS})

# VTK: mesh export (.vtu/.vtk) later; found now so every module sees the same VTK.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy)

# TCLAP: header-only command-line parser for the CLIs.
find_path(TCLAP_INCLUDE_DIR tclap/CmdLine.h)
if(NOT TCLAP_INCLUDE_DIR)
  message(FATAL_ERROR "TCLAP not found (Debian: apt-get install libtclap-dev)")
endif()
add_library(dscseg_tclap INTERFACE)
target_include_directories(dscseg_tclap SYSTEM INTERFACE ${TCLAP_INCLUDE_DIR})

# TetGen 1.5 (AGPL-3.0): an optional component, ON when found. Binaries built with it
# are covered by the AGPL-3.0; -DDSCSEG_USE_TETGEN=OFF builds a pure Apache-2.0 tree.
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY NAMES tet tetgen)
if(TETGEN_INCLUDE_DIR AND TETGEN_LIBRARY)
  set(DSCSEG_TETGEN_FOUND ON)
else()
  set(DSCSEG_TETGEN_FOUND OFF)
endif()
option(DSCSEG_USE_TETGEN "Build the optional TetGen (AGPL-3.0) component" ${DSCSEG_TETGEN_FOUND})
if(DSCSEG_USE_TETGEN)
  if(NOT DSCSEG_TETGEN_FOUND)
    message(FATAL_ERROR "DSCSEG_USE_TETGEN=ON but tetgen.h/libtet were not found (Debian: libtet1.5-dev)")
  endif()
  add_library(dscseg_tetgen INTERFACE)
  target_include_directories(dscseg_tetgen SYSTEM INTERFACE ${TETGEN_INCLUDE_DIR})
  target_link_libraries(dscseg_tetgen INTERFACE ${TETGEN_LIBRARY})
  target_compile_definitions(dscseg_tetgen INTERFACE TETLIBRARY)
  message(STATUS "TetGen component: ON (${TETGEN_LIBRARY}); binaries are AGPL-3.0")
else()
  message(STATUS "TetGen component: OFF")
endif()

include(cmake/DSCSegInstall.cmake)
add_subdirectory(Modules)
add_subdirectory(CLI)

# What other CMake projects find: find_package(DSCSeg COMPONENTS Mesh ITK ...).
set(DSCSEG_COMPONENTS Common Image Orientation Mesh Phantom Segmentation IO Export ITK Preview)
if(DSCSEG_USE_TETGEN)
  list(APPEND DSCSEG_COMPONENTS FEM)
  # dscfem links TetGen privately; a static dscfem carries that link into the export.
  set_target_properties(dscseg_tetgen PROPERTIES EXPORT_NAME TetGen)
  install(TARGETS dscseg_tetgen EXPORT DSCSegTargets)
endif()
string(REPLACE ";" " " DSCSEG_ITK_COMPONENTS_TEXT "${DSCSEG_ITK_COMPONENTS}")
install(EXPORT DSCSegTargets NAMESPACE DSCSeg:: DESTINATION ${DSCSEG_INSTALL_CMAKEDIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/DSCSegConfig.cmake.in ${CMAKE_BINARY_DIR}/DSCSegConfig.cmake
  INSTALL_DESTINATION ${DSCSEG_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/DSCSegConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/DSCSegConfig.cmake ${CMAKE_BINARY_DIR}/DSCSegConfigVersion.cmake
  DESTINATION ${DSCSEG_INSTALL_CMAKEDIR})

if(DSCSEG_BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(Testing)
endif()

# After the tests are enabled: the bindings register a CTest test of their own.
add_subdirectory(Wrapping)
