# dscmesh: the Deformable Simplicial Complex engine. Depends on Eigen only.
add_library(dscmesh
  src/Complex.cxx
)
target_include_directories(dscmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dscmesh PUBLIC Eigen3::Eigen)
if(DSCSEG_PARANOID)
  target_compile_definitions(dscmesh PRIVATE DSC_PARANOID=1)
endif()
dscseg_warnings(dscmesh)
