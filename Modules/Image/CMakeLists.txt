# dscimage: ITK-free volume type and intensity tools (statistics, rescaling, Otsu).
add_library(dscimage
  src/VolumeStatistics.cxx
  src/IntensityRescale.cxx
  src/IntensityHistogram.cxx
  src/OtsuThresholds.cxx
  src/SeparableFilter.cxx
  src/GaussianBlur.cxx
  src/PlanarGaussian.cxx
  src/EdgePreservingDiffusion.cxx
  src/MixtureThresholds.cxx
  src/ThresholdClasses.cxx
  src/PhaseCount.cxx
  src/PaddingMask.cxx
  src/ProbabilityMaps.cxx
)
dscseg_library(dscimage Image)
target_link_libraries(dscimage PUBLIC dsccommon)
dscseg_warnings(dscimage)
