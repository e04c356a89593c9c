# dscphantom: ITK-free synthetic multi-phase volumes with analytic ground truth.
add_library(dscphantom
  src/Shapes.cxx
  src/Phantom.cxx
  src/PhantomParameters.cxx
  src/DefaultPhantom.cxx
  src/ElectrodePhantom.cxx
  src/GaussianNoise.cxx
  src/GeneratePhantom.cxx
)
target_include_directories(dscphantom PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dscphantom PUBLIC dscimage dsccommon)
dscseg_warnings(dscphantom)
