# dscorientation: structure-tensor fibre orientation and its probability maps. No ITK.
add_library(dscorientation
  src/StructureTensor.cxx
  src/OrientationMaps.cxx
)
dscseg_library(dscorientation Orientation)
target_link_libraries(dscorientation PUBLIC dscimage dsccommon PRIVATE Eigen3::Eigen)
dscseg_warnings(dscorientation)
