# Benchmark programs: they print the figures the issues ask for; never part of CTest
# (timing does not belong in pass/fail tests). Results: Documentation/Benchmarks.md.
add_executable(DSCDeformBenchmark DeformBenchmark.cxx)
target_link_libraries(DSCDeformBenchmark PRIVATE dscmesh)
dscseg_warnings(DSCDeformBenchmark)
add_subdirectory(Baselines)

add_executable(DSCSegmentationBenchmark SegmentationBenchmark.cxx SpeedBenchmark.cxx HardCasesBenchmark.cxx
  FibresBenchmark.cxx PhaseCountBenchmark.cxx)
target_link_libraries(DSCSegmentationBenchmark PRIVATE dscitk dscio dscsegmentation dscphantom dscorientation
  dscbaselines)
dscseg_warnings(DSCSegmentationBenchmark)

# The FEM-grade pass (only with the optional TetGen component).
if(DSCSEG_USE_TETGEN)
  add_executable(DSCFemBenchmark FemBenchmark.cxx)
  target_link_libraries(DSCFemBenchmark PRIVATE dscfem dscitk dscsegmentation dscphantom)
  dscseg_warnings(DSCFemBenchmark)
endif()

# Sub-voxel interface accuracy against voxel surfaces (discrete marching cubes).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersGeneral)
add_executable(DSCSurfaceDistanceBenchmark SurfaceDistanceBenchmark.cxx)
target_link_libraries(DSCSurfaceDistanceBenchmark PRIVATE dscitk dscsegmentation dscphantom dscbaselines
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersGeneral)
dscseg_warnings(DSCSurfaceDistanceBenchmark)

# CGAL Mesh_3 on the ground-truth label map against DSCSeg (tetrahedra against
# interface accuracy). CGAL is a benchmark-only, optional dependency (Debian: libcgal-dev,
# header-only); without it this program is skipped.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  add_executable(DSCCgalMeshBenchmark CgalMeshBenchmark.cxx)
  target_link_libraries(DSCCgalMeshBenchmark PRIVATE dscitk dscio dscexport dscsegmentation dscphantom CGAL::CGAL)
  # CGAL sits in /usr/include, a system directory: its own warnings stay out of ours.
  dscseg_warnings(DSCCgalMeshBenchmark)
  message(STATUS "Benchmarks: DSCCgalMeshBenchmark with CGAL ${CGAL_VERSION}")
else()
  message(STATUS "Benchmarks: CGAL not found, DSCCgalMeshBenchmark skipped (Debian: apt-get install libcgal-dev)")
endif()

# DSCBatch on 20 small DICOM series: --jobs 1 against --jobs 2, and a stopped, resumed
# batch. Writes the series with the tests' DICOM writer (ITK's GDCMImageIO).
add_executable(DSCBatchBenchmark BatchBenchmark.cxx ${PROJECT_SOURCE_DIR}/Testing/Unit/SyntheticDicom.cxx)
target_include_directories(DSCBatchBenchmark PRIVATE ${PROJECT_SOURCE_DIR}/Testing/Unit)
target_include_directories(DSCBatchBenchmark SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
target_link_libraries(DSCBatchBenchmark PRIVATE dscphantom ${ITK_LIBRARIES})
add_dependencies(DSCBatchBenchmark DSCBatch DSCSegmentation)
dscseg_warnings(DSCBatchBenchmark)
