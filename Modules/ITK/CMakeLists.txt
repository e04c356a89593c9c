# dscitk: the ITK face of the segmentation (itk::DSCSegmentationImageFilter, header-only
# template) and the conversion of results to the input's physical space.
add_library(dscitk src/PhysicalOutput.cxx)
target_include_directories(dscitk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${PROJECT_SOURCE_DIR}/Modules/Export/include)
target_include_directories(dscitk SYSTEM PUBLIC ${ITK_INCLUDE_DIRS})
target_link_libraries(dscitk PUBLIC dscsegmentation ${ITK_LIBRARIES})
dscseg_warnings(dscitk)
