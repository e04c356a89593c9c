# dscbaselines: voxel segmentation pipelines (Otsu, Gaussian + Otsu, curvature diffusion +
# Otsu, a Potts model by ICM) that the DSC segmentation's accuracy is compared against in
# the same benchmark run. A benchmark reference, not a product feature: nothing in
# Modules/ or CLI/ links it.

# The curvature diffusion filter lives in ITKAnisotropicSmoothing, which the top-level
# project does not request. Finding ITK again here sets ITK_INCLUDE_DIRS/ITK_LIBRARIES for
# this directory only; only src/CurvatureDiffusionOtsuLabels.cxx sees ITK headers.
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKAnisotropicSmoothing)

add_library(dscbaselines
  src/OtsuLabels.cxx
  src/GaussianOtsuLabels.cxx
  src/CurvatureDiffusionOtsuLabels.cxx
  src/PottsIcm.cxx
  src/PottsOnMaps.cxx
  src/LabelOrder.cxx
  src/LabelAgreement.cxx
)
target_include_directories(dscbaselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(dscbaselines SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(dscbaselines PUBLIC dscimage dsccommon PRIVATE dscio ${ITK_LIBRARIES})
dscseg_warnings(dscbaselines)

# Accuracy and time of every baseline on the default phantom. Results:
# Documentation/VoxelBaselines.md.
add_executable(DSCVoxelBaselineBenchmark VoxelBaselineBenchmark.cxx)
target_link_libraries(DSCVoxelBaselineBenchmark PRIVATE dscbaselines dscphantom)
dscseg_warnings(DSCVoxelBaselineBenchmark)
