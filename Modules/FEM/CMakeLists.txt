# dscfem: the optional FEM-grade re-meshing (TetGen 1.5, AGPL-3.0). Built only when
# DSCSEG_USE_TETGEN is ON; this is the one place in the tree that includes tetgen.h
# (privately: the public headers expose only dsc types).
add_library(dscfem
  src/BoundaryGrading.cxx
  src/FemRemesh.cxx
  src/SliverRemoval.cxx
  src/TetMeshQuality.cxx
)
dscseg_library(dscfem FEM)
target_link_libraries(dscfem PUBLIC dscexport dsccommon PRIVATE dscmesh dscseg_tetgen)  # the engine's geometry and face table
dscseg_warnings(dscfem)
