# The FEM pass's parameters, defaults and ranges (header only, no TetGen): the command
# line's options, --help and Slicer description read them in every build.
add_library(dscfemparameters INTERFACE)
target_include_directories(dscfemparameters INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(dscfemparameters INTERFACE dsccommon)
if(NOT DSCSEG_USE_TETGEN)
  return()
endif()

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
