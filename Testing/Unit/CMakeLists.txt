# dscseg_add_gtest(<name> SOURCES <files...> LIBS <targets...>)
# One GoogleTest executable (in bin/), its tests discovered into CTest. Every test sees
#   DSCSEG_DATA_DIR  the real scans (../shared/data; may be absent: GTEST_SKIP then)
#   DSCSEG_BIN_DIR   where the project's executables are

# Seconds a test may take: sanitizers slow the engine's tests about five times.
if(DSCSEG_SANITIZE)
  set(DSCSEG_TEST_TIMEOUT 1800)
else()
  set(DSCSEG_TEST_TIMEOUT 300)
endif()

function(dscseg_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DSCSEG_DATA_DIR="${DSCSEG_DATA_DIR}"
    DSCSEG_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  dscseg_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${DSCSEG_TEST_TIMEOUT})
endfunction()

# Test helpers that need ITK (writing synthetic DICOM, the reference Otsu calculator).
add_library(dscseg_itk_for_tests INTERFACE)
target_include_directories(dscseg_itk_for_tests SYSTEM INTERFACE ${ITK_INCLUDE_DIRS})
target_link_libraries(dscseg_itk_for_tests INTERFACE ${ITK_LIBRARIES})

dscseg_add_gtest(StagedOutputTest SOURCES StagedOutputTest.cxx LIBS dsccommon)
dscseg_add_gtest(ParallelTest SOURCES ParallelTest.cxx LIBS dsccommon)
dscseg_add_gtest(HugePagesTest SOURCES HugePagesTest.cxx LIBS dsccommon)
dscseg_add_gtest(HeapRetentionTest SOURCES HeapRetentionTest.cxx LIBS dsccommon)
dscseg_add_gtest(RunEstimateTest SOURCES RunEstimateTest.cxx LIBS dscsegmentation)
dscseg_add_gtest(PhantomTest SOURCES PhantomTest.cxx LIBS dscphantom)
dscseg_add_gtest(OrientationTest SOURCES OrientationTest.cxx LIBS dscorientation dscphantom)
dscseg_add_gtest(RescaleTest SOURCES RescaleTest.cxx LIBS dscimage)
dscseg_add_gtest(PlanarGaussianTest SOURCES PlanarGaussianTest.cxx LIBS dscimage)
dscseg_add_gtest(EdgePreservingDiffusionTest SOURCES EdgePreservingDiffusionTest.cxx LIBS dscimage dscphantom)
dscseg_add_gtest(PhaseCountTest SOURCES PhaseCountTest.cxx LIBS dscimage dscphantom)
dscseg_add_gtest(PaddingMaskTest SOURCES PaddingMaskTest.cxx LIBS dscimage dscphantom)
dscseg_add_gtest(OtsuTest SOURCES OtsuTest.cxx LIBS dscimage dscphantom dscseg_itk_for_tests)
dscseg_add_gtest(ImageWriterTest SOURCES ImageWriterTest.cxx LIBS dscio dscphantom)
dscseg_add_gtest(ImageReaderTest SOURCES ImageReaderTest.cxx SyntheticDicom.cxx LIBS dscio dscphantom dscseg_itk_for_tests)
target_compile_definitions(ImageReaderTest PRIVATE DSCSEG_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions/ImageReaderFuzzer")
dscseg_add_gtest(ChildProcessReadTest SOURCES ChildProcessReadTest.cxx LIBS dscio)
target_include_directories(ChildProcessReadTest PRIVATE ${PROJECT_SOURCE_DIR}/Modules/IO/src)
dscseg_add_gtest(DicomFileCheckTest SOURCES DicomFileCheckTest.cxx LIBS dscio)
target_include_directories(DicomFileCheckTest PRIVATE ${PROJECT_SOURCE_DIR}/Modules/IO/src)
dscseg_add_gtest(DSCBatchTest SOURCES DSCBatchTest.cxx SyntheticDicom.cxx LIBS dscseg_itk_for_tests)
add_dependencies(DSCBatchTest DSCBatch DSCSegmentation)
target_compile_definitions(DSCBatchTest PRIVATE DSCSEG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
dscseg_add_gtest(DicomSeriesTest SOURCES DicomSeriesTest.cxx SyntheticDicom.cxx LIBS dscio dscseg_itk_for_tests)
dscseg_add_gtest(CLIBadInputTest SOURCES CLIBadInputTest.cxx SyntheticDicom.cxx LIBS dscseg_itk_for_tests dscio)
add_dependencies(CLIBadInputTest DSCSegmentation DSCPhantom)

# The DSC engine: no ITK; the validator runs after every operation.
dscseg_add_gtest(MeshComplexTest SOURCES MeshComplexTest.cxx LIBS dscmesh)
dscseg_add_gtest(HandleSortTest SOURCES HandleSortTest.cxx LIBS dscmesh)
target_include_directories(HandleSortTest PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Mesh/src)  # an internal header
dscseg_add_gtest(MeshOperationsTest SOURCES MeshOperationsTest.cxx LIBS dscmesh)
dscseg_add_gtest(RingTriangulationTest SOURCES RingTriangulationTest.cxx LIBS dscmesh)
dscseg_add_gtest(MeshDeformTest SOURCES MeshDeformTest.cxx LIBS dscmesh)
dscseg_add_gtest(MeshMeasuresTest SOURCES MeshMeasuresTest.cxx LIBS dscmesh)
dscseg_add_gtest(MeshMeasuresAnalyticTest SOURCES MeshMeasuresAnalyticTest.cxx LIBS dscmesh)

# Voxel baselines of the accuracy benchmark (dscbaselines lives with the benchmarks).
if(DSCSEG_BUILD_BENCHMARKS)
  dscseg_add_gtest(VoxelBaselineTest SOURCES VoxelBaselineTest.cxx LIBS dscbaselines dscphantom)
endif()

# The segmentation model (no ITK).
dscseg_add_gtest(SegmentationTest SOURCES SegmentationTest.cxx LIBS dscsegmentation dscphantom)
dscseg_add_gtest(RampBandsTest SOURCES RampBandsTest.cxx LIBS dscsegmentation)
dscseg_add_gtest(ThinLayersTest SOURCES ThinLayersTest.cxx LIBS dscsegmentation)
dscseg_add_gtest(ImageModelTest SOURCES ImageModelTest.cxx LIBS dscsegmentation dscphantom)
dscseg_add_gtest(DataTermTest SOURCES DataTermTest.cxx LIBS dscsegmentation)
dscseg_add_gtest(RelabellingTest SOURCES RelabellingTest.cxx LIBS dscsegmentation dscphantom)
dscseg_add_gtest(PhaseWarningsTest SOURCES PhaseWarningsTest.cxx LIBS dscsegmentation dscphantom)

# Mesh export (Modules/Export): every format read back by a third-party reader (meshio
# via Debian's /usr/bin/python3, VTK's readers, HDF5), surfaces, label maps, failures.
set(DSCSEG_EXPORT_TEST_DEFS
  DSCSEG_EXPORT_ROUNDTRIP_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/export_roundtrip.py"
  DSCSEG_MESHCHECK_SCRIPT="${CMAKE_SOURCE_DIR}/../shared/tools/meshcheck.py")
dscseg_add_gtest(ExportRoundTripTest SOURCES ExportRoundTripTest.cxx LIBS dscexport)
dscseg_add_gtest(ExportVtuTest SOURCES ExportVtuTest.cxx LIBS dscexport VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy)
find_package(ZLIB REQUIRED)  # the test inflates with zlib itself too
dscseg_add_gtest(ParallelZLibCompressorTest SOURCES ParallelZLibCompressorTest.cxx LIBS dscexport VTK::CommonCore VTK::IOCore ZLIB::ZLIB)
target_include_directories(ParallelZLibCompressorTest PRIVATE ${PROJECT_SOURCE_DIR}/Modules/Export/src)
dscseg_add_gtest(ExportSurfaceTest SOURCES ExportSurfaceTest.cxx LIBS dscexport)
dscseg_add_gtest(ExportRasterizeTest SOURCES ExportRasterizeTest.cxx LIBS dscexport)
dscseg_add_gtest(ExportOutputErrorTest SOURCES ExportOutputErrorTest.cxx LIBS dscexport)
foreach(t ExportRoundTripTest ExportVtuTest ExportSurfaceTest ExportRasterizeTest ExportOutputErrorTest)
  target_compile_definitions(${t} PRIVATE ${DSCSEG_EXPORT_TEST_DEFS})
endforeach()
find_package(HDF5 COMPONENTS C QUIET)
if(HDF5_FOUND)
  target_include_directories(ExportRoundTripTest SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  target_link_libraries(ExportRoundTripTest PRIVATE ${HDF5_C_LIBRARIES})
  target_compile_definitions(ExportRoundTripTest PRIVATE DSCSEG_TEST_HDF5 ${HDF5_C_DEFINITIONS} ${HDF5_DEFINITIONS})
endif()

# The ITK filter face.
dscseg_add_gtest(ITKFilterTest SOURCES ITKFilterTest.cxx LIBS dscitk dscio dscphantom)

# The main job end to end through the executable.
dscseg_add_gtest(CLISegmentationTest SOURCES CLISegmentationTest.cxx LIBS dscio dscphantom)
add_dependencies(CLISegmentationTest DSCSegmentation DSCPhantom)

# The quick-look preview PNG (Modules/Preview), read back with VTK's PNG reader.
dscseg_add_gtest(PreviewTest SOURCES PreviewTest.cxx LIBS dscpreview dscphantom)
target_link_libraries(PreviewTest PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage)
dscseg_add_gtest(MeshCoarseningTest SOURCES MeshCoarseningTest.cxx LIBS dscmesh)
dscseg_add_gtest(MeshFairingTest SOURCES MeshFairingTest.cxx LIBS dscmesh)
dscseg_add_gtest(MeshQualityPassTest SOURCES MeshQualityPassTest.cxx LIBS dscmesh dscsegmentation)

# DSCSegmentation as a 3D Slicer CLI module: --xml parsed by Debian's python3, the command
# line Slicer builds, progress tags, return parameters, SIGTERM.
dscseg_add_gtest(SlicerCLITest SOURCES SlicerCLITest.cxx LIBS dsccommon)
add_dependencies(SlicerCLITest DSCSegmentation DSCPhantom)
dscseg_add_gtest(ParameterAgreementTest SOURCES ParameterAgreementTest.cxx LIBS dscsegcli dscitk)
dscseg_add_gtest(RealDataSegmentationTest SOURCES RealDataSegmentationTest.cxx LIBS dscsegmentation dscio)

# The optional TetGen (AGPL-3.0) component.
if(DSCSEG_USE_TETGEN)
  dscseg_add_gtest(FemRemeshTest SOURCES FemRemeshTest.cxx LIBS dscfem dscmesh dscsegmentation dscphantom)
  dscseg_add_gtest(BoundaryGradingTest SOURCES BoundaryGradingTest.cxx LIBS dscfem dscmesh)
  dscseg_add_gtest(SliverRemovalTest SOURCES SliverRemovalTest.cxx LIBS dscfem dscmesh)
endif()

# Exported interface vertices on the analytic phantom's surfaces, in world coordinates.
dscseg_add_gtest(CLISurfaceAccuracyTest SOURCES CLISurfaceAccuracyTest.cxx LIBS dscphantom)
add_dependencies(CLISurfaceAccuracyTest DSCSegmentation DSCPhantom)

# --fem-quality end to end (refused in builds without TetGen).
dscseg_add_gtest(CLIFemQualityTest SOURCES CLIFemQualityTest.cxx LIBS dsccommon)
add_dependencies(CLIFemQualityTest DSCSegmentation DSCPhantom)
if(DSCSEG_USE_TETGEN)
  target_compile_definitions(CLIFemQualityTest PRIVATE DSCSEG_HAVE_TETGEN)
endif()
