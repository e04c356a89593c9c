# dscitk: the ITK face of the segmentation, itk::DSCSegmentationImageFilter and
# itk::OrientationProbabilityImageFilter (header-only templates over the library's
# ITK-free segmentation, orientation maps and physical output).
add_library(dscitk INTERFACE)
dscseg_library(dscitk ITK)
target_include_directories(dscitk SYSTEM INTERFACE ${ITK_INCLUDE_DIRS})
target_link_libraries(dscitk INTERFACE dscsegmentation dscorientation dscexport ${ITK_LIBRARIES})
