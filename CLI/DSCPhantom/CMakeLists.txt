add_executable(DSCPhantom DSCPhantom.cxx)
target_link_libraries(DSCPhantom PRIVATE dscphantom dscio dsccliutil dscseg_tclap)
dscseg_warnings(DSCPhantom)
install(TARGETS DSCPhantom RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
