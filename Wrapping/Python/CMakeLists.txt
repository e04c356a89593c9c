pybind11_add_module(dscseg NO_EXTRAS DSCSegModule.cxx)  # no LTO: keeps the build quiet and quick
target_link_libraries(dscseg PRIVATE dscsegmentation dscorientation dscexport)  # no ITK: numpy in, arrays and files out
set_target_properties(dscseg PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
dscseg_warnings(dscseg)
# Where Debian's python3 looks, for /usr and for /usr/local alike.
set(DSCSEG_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
  CACHE STRING "Install folder of the Python module, relative to the prefix")
install(TARGETS dscseg LIBRARY DESTINATION ${DSCSEG_PYTHON_INSTALL_DIR})

if(DSCSEG_BUILD_TESTING)
  add_test(NAME PythonWrapping
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_dscseg.py)
  set_tests_properties(PythonWrapping PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DSCSEG_BIN=${CMAKE_BINARY_DIR}/bin" TIMEOUT 300)
endif()
