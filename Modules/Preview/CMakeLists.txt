# dscpreview: a headless quick-look PNG (three orthogonal mid-slices with label
# boundaries). VTK stays inside the source: the header exposes only dsc types.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOImage)

add_library(dscpreview src/Preview.cxx)
dscseg_library(dscpreview Preview)
target_link_libraries(dscpreview
  PUBLIC dscexport dscimage dsccommon
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
dscseg_warnings(dscpreview)
