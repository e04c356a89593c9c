# Projects of DSCSeg users, built against an install of this tree in a temporary prefix:
# an ITK pipeline with the segmentation filter, and the engine alone; and the installed
# programs and Python module, run from such a prefix.
set(work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME External.EngineOnly
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/EngineOnly
                 -DWORK=${work}/engine -DRUN=engine_only -P ${CMAKE_CURRENT_SOURCE_DIR}/RunExternalProject.cmake)
add_test(NAME External.ItkPipeline
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/ItkPipeline
                 -DWORK=${work}/itk "-DRUN=segment_nrrd;${work}/phantom.nrrd;${work}/itk/mesh.vtu;3"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/RunExternalProject.cmake)
add_test(NAME External.InstalledPrograms
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${work}/installed
                 -DEXPECT_PYTHON=$<TARGET_EXISTS:dscseg> -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckInstalledPrograms.cmake)
add_test(NAME External.Phantom COMMAND DSCPhantom ${work}/phantom.nrrd ${work}/phantom_labels.nrrd --size 24)
set_tests_properties(External.Phantom PROPERTIES FIXTURES_SETUP external_phantom)
set_tests_properties(External.ItkPipeline PROPERTIES FIXTURES_REQUIRED external_phantom)
# Each installs into a prefix folder of its own; two compile a project against it (the
# ITK one is the longest test to build), so they run alone.
set_tests_properties(External.EngineOnly External.ItkPipeline External.InstalledPrograms PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
