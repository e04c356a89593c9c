find_package(Threads REQUIRED)

# dscsegcli: option parsing, input loading, the segmentation stage and the reports,
# separable from main() so that options and stages can be added piece by piece.
add_library(dscsegcli STATIC
  SegmentationOptions.cxx
  InputLoading.cxx
  InfoReport.cxx
  SegmentationRun.cxx
  StatsReport.cxx
  MeasurementsReport.cxx
  ParameterTable.cxx
  HelpText.cxx
  RunControl.cxx
  FemStage.cxx
  OrientationStage.cxx
)
target_include_directories(dscsegcli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dscsegcli PUBLIC dscio dscimage dscorientation dscitk dscexport dscpreview dsccliutil dscfemparameters PRIVATE dscseg_tclap
  Threads::Threads)
# The module description points at the walkthrough as installed.
include(GNUInstallDirs)
set_source_files_properties(ParameterTable.cxx PROPERTIES COMPILE_DEFINITIONS
  "DSCSEG_DOCUMENTATION_URL=\"file://${CMAKE_INSTALL_FULL_DOCDIR}/Slicer.md\"")
dscseg_warnings(dscsegcli)
# --fem-quality: the optional TetGen (AGPL-3.0) component.
if(DSCSEG_USE_TETGEN)
  target_link_libraries(dscsegcli PUBLIC dscfem)
  set_property(SOURCE FemStage.cxx SegmentationOptions.cxx APPEND PROPERTY COMPILE_DEFINITIONS DSCSEG_HAVE_TETGEN)
endif()

add_executable(DSCSegmentation DSCSegmentation.cxx)
target_link_libraries(DSCSegmentation PRIVATE dscsegcli)
dscseg_warnings(DSCSegmentation)

# Install layout for 3D Slicer: add <prefix>/lib/DSCSeg/cli-modules to Slicer's
# "Additional module paths" (Documentation/Slicer.md). Slicer runs every executable
# there with --xml; on Linux the name must have no '.'.
install(TARGETS DSCSegmentation RUNTIME DESTINATION lib/DSCSeg/cli-modules)
# And on the PATH, beside DSCBatch, which runs it for every case.
install(TARGETS DSCSegmentation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/Documentation/Slicer.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
