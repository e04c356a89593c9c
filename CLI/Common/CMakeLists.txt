# dsccliutil: small helpers shared by the command-line programs.
add_library(dsccliutil STATIC CommaList.cxx ErrorReporting.cxx SectionedHelp.cxx)
target_include_directories(dsccliutil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dsccliutil PUBLIC dsccommon dscseg_tclap)
dscseg_warnings(dsccliutil)
