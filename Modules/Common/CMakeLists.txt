# dsccommon: what every module shares: typed errors, one-line messages, atomic file
# output (write to a temporary name, rename when complete; a run's files together),
# deterministic threads, the memory the process may use, and parameter ranges.
find_package(Threads REQUIRED)
add_library(dsccommon src/Parallel.cxx src/StagedFile.cxx src/OutputTransaction.cxx src/SystemMemory.cxx src/ParameterRange.cxx src/HugePages.cxx
  src/HeapRetention.cxx)
dscseg_library(dsccommon Common)
target_link_libraries(dsccommon PUBLIC Threads::Threads)
dscseg_warnings(dsccommon)
# dsc/Version.h: the version of project(), for the libraries, the programs and Python.
configure_file(Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/dsc/Version.h @ONLY)
target_include_directories(dsccommon PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/dsc/Version.h DESTINATION ${DSCSEG_INSTALL_INCLUDEDIR}/dsc)
