# Command-line programs; executables land in ${CMAKE_BINARY_DIR}/bin.
add_subdirectory(Common)
add_subdirectory(DSCPhantom)
add_subdirectory(DSCSegmentation)
add_subdirectory(DSCBatch)
