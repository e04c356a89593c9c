# dscpreview: a headless quick-look PNG (three orthogonal mid-slices with label
# boundaries). VTK stays inside the source: the header exposes only dsc types.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)

add_library(dscpreview src/Preview.cxx)
target_include_directories(dscpreview PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(dscpreview
  PUBLIC dscexport dscimage dsccommon
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
dscseg_warnings(dscpreview)
