# dscitk: the ITK face of the segmentation (itk::DSCSegmentationImageFilter, header-only
# template) and the conversion of results to the input's physical space.
add_library(dscitk src/PhysicalOutput.cxx)
dscseg_library(dscitk ITK)
target_include_directories(dscitk SYSTEM PUBLIC ${ITK_INCLUDE_DIRS})
target_link_libraries(dscitk PUBLIC dscsegmentation dscexport ${ITK_LIBRARIES})
dscseg_warnings(dscitk)
