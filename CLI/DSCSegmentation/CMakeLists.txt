# dscsegcli: option parsing, input loading and the --info report, separable from main()
# so that new options and the segmentation stage can be added piece by piece.
add_library(dscsegcli STATIC
  SegmentationOptions.cxx
  InputLoading.cxx
  InfoReport.cxx
)
target_include_directories(dscsegcli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dscsegcli PUBLIC dscio dscimage dsccliutil PRIVATE dscseg_tclap)
dscseg_warnings(dscsegcli)

add_executable(DSCSegmentation DSCSegmentation.cxx)
target_link_libraries(DSCSegmentation PRIVATE dscsegcli)
dscseg_warnings(DSCSegmentation)
