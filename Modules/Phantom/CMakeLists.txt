# dscphantom: ITK-free synthetic multi-phase volumes with analytic ground truth.
add_library(dscphantom
  src/Shapes.cxx
  src/Phantom.cxx
  src/PhantomParameters.cxx
  src/DefaultPhantom.cxx
  src/ElectrodePhantom.cxx
  src/LaminatePhantom.cxx
  src/LayersPhantom.cxx
  src/GaussianNoise.cxx
  src/GeneratePhantom.cxx
)
dscseg_library(dscphantom Phantom)
target_link_libraries(dscphantom PUBLIC dscimage dsccommon)
dscseg_warnings(dscphantom)
