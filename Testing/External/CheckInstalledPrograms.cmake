# ctest: installs this build into a fresh prefix and runs what a user finds there: the
# programs on the PATH (DSCPhantom makes a volume, DSCBatch segments it through the
# installed DSCSegmentation) and the Python module from its install folder.
# -D arguments: BUILD_DIR, WORK (a scratch folder), EXPECT_PYTHON (1 when the build has
# the Python module).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/Step.cmake)
step(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix)
set(bin ${WORK}/prefix/bin)
foreach(program DSCSegmentation DSCPhantom DSCBatch)
  if(NOT EXISTS ${bin}/${program})
    message(FATAL_ERROR "${program} is not installed in ${bin}")
  endif()
endforeach()
step(${bin}/DSCPhantom ${WORK}/volume.nrrd ${WORK}/volume_labels.nrrd --size 20)
step(${bin}/DSCBatch ${WORK}/volume.nrrd ${WORK}/batch --quiet --edge-voxels 3)
if(NOT EXISTS ${WORK}/batch/volumes/volume/mesh.vtu)
  message(FATAL_ERROR "the installed DSCBatch wrote no mesh:\n${last_output}")
endif()
if(EXPECT_PYTHON)
  # Where Debian's python3 looks below a prefix (/usr/local/lib/python3.X/dist-packages).
  file(GLOB module ${WORK}/prefix/lib/python3.*/dist-packages/dscseg*.so)
  if(NOT module)
    message(FATAL_ERROR "the Python module is not installed in <prefix>/lib/python3.X/dist-packages")
  endif()
  get_filename_component(python_dir ${module} DIRECTORY)
  step(${CMAKE_COMMAND} -E env PYTHONPATH=${python_dir} PYTHONNOUSERSITE=1 /usr/bin/python3 -c
       "import dscseg, numpy as np, sys; assert dscseg.__file__.startswith(sys.argv[1]), dscseg.__file__; r = dscseg.segment(np.repeat(np.linspace(0, 1, 16, dtype=np.float32), 256).reshape(16, 16, 16), phases=2); assert r['phases'] == 2"
       ${WORK}/prefix)
endif()
