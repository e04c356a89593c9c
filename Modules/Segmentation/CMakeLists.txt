# dscsegmentation: the Mumford-Shah model on the DSC engine. No ITK, no VTK.
add_library(dscsegmentation
  src/DataTerm.cxx
  src/InitialComplex.cxx
  src/MemoryBudget.cxx
  src/RunEstimate.cxx
  src/ImageModel.cxx
  src/InterfaceForces.cxx
  src/PhysicalOutput.cxx
  src/PhaseWarnings.cxx
  src/Relabelling.cxx
  src/Segmentation.cxx
  src/RampBands.cxx
  src/ThinLayers.cxx
  src/TriangleQuadrature.cxx
  src/VoxelClasses.cxx
  src/VoxelLabelling.cxx
)
dscseg_library(dscsegmentation Segmentation)
target_link_libraries(dscsegmentation PUBLIC dscmesh dscimage)
dscseg_warnings(dscsegmentation)
