# dsccommon: what every module shares: typed errors, one-line messages, atomic file
# output (write to a temporary name, rename when complete; a run's files together),
# deterministic threads and the memory the process may use.
find_package(Threads REQUIRED)
add_library(dsccommon src/Parallel.cxx src/StagedFile.cxx src/OutputTransaction.cxx src/SystemMemory.cxx)
dscseg_library(dsccommon Common)
target_link_libraries(dsccommon PUBLIC Threads::Threads)
dscseg_warnings(dsccommon)
