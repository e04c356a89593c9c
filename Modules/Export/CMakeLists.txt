# dscexport: writing the labelled TetMesh for other programs (Slicer, Gmsh, CalculiX,
# FEBio, dolfinx, TetGen, ParaView), phase surfaces, and rasterising it to a label map.
# VTK and HDF5 stay inside the sources: the public headers expose only dsc types.
add_library(dscexport
  src/ExportPhases.cxx
  src/PhasePalette.cxx
  src/MeshExport.cxx
  src/VtkGridWriters.cxx
  src/ParallelZLibCompressor.cxx
  src/GmshWriter.cxx
  src/AbaqusWriter.cxx
  src/MeditWriter.cxx
  src/TetGenWriter.cxx
  src/FebioWriter.cxx
  src/XdmfWriter.cxx
  src/PhaseSurface.cxx
  src/SurfaceWriters.cxx
  src/LabelRasterizer.cxx
  src/ColourTable.cxx
)
dscseg_library(dscexport Export)
find_package(ZLIB REQUIRED)  # the .vtu blocks deflated on all threads (ParallelZLibCompressor.cxx)
target_link_libraries(dscexport
  PUBLIC dscimage dsccommon
  PRIVATE dscmesh VTK::CommonCore VTK::CommonDataModel VTK::IOCore VTK::IOXML VTK::IOLegacy ZLIB::ZLIB)

# HDF5 for the XDMF heavy data (Debian: libhdf5-dev, a VTK/ITK dependency). Without it
# .xdmf is still written, with the arrays inline (XdmfHeavyData::Xml).
find_package(HDF5 COMPONENTS C QUIET)
if(HDF5_FOUND)
  target_include_directories(dscexport SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(dscexport PRIVATE ${HDF5_C_LIBRARIES})
  target_compile_definitions(dscexport PRIVATE DSCSEG_HAVE_HDF5 ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
  message(STATUS "Export: XDMF with HDF5 (${HDF5_VERSION})")
else()
  message(STATUS "Export: HDF5 not found, XDMF arrays inline only")
endif()
dscseg_warnings(dscexport)
