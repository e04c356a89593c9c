# dscmesh: the Deformable Simplicial Complex engine. Depends on Eigen only: no ITK, no VTK.
add_library(dscmesh
  src/BlockPartition.cxx
  src/Coarsening.cxx
  src/Complex.cxx
  src/Deform.cxx
  src/EdgeCollapse.cxx
  src/EdgeRemoval.cxx
  src/EdgeSplit.cxx
  src/FaceMatching.cxx
  src/Geometry.cxx
  src/InterfaceFaces.cxx
  src/InterfaceFairing.cxx
  src/InterfaceFan.cxx
  src/Lattice.cxx
  src/Measures.cxx
  src/MultiFaceRemoval.cxx
  src/Repair.cxx
  src/Smoothing.cxx
  src/Validator.cxx
)
dscseg_library(dscmesh Mesh)
target_link_libraries(dscmesh PUBLIC Eigen3::Eigen dsccommon)
dscseg_warnings(dscmesh)
