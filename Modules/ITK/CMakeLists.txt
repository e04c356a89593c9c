# dscitk: the ITK face of the segmentation, itk::DSCSegmentationImageFilter (a
# header-only template over the library's ITK-free segmentation and physical output).
add_library(dscitk INTERFACE)
dscseg_library(dscitk ITK)
target_include_directories(dscitk SYSTEM INTERFACE ${ITK_INCLUDE_DIRS})
target_link_libraries(dscitk INTERFACE dscsegmentation dscexport ${ITK_LIBRARIES})
