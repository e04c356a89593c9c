# Python bindings (pybind11 + numpy): the segmentation on a numpy volume, without ITK.
# Optional: built when pybind11 and the Python development files are found.
if(DSCSEG_SANITIZE)  # python3 itself is not instrumented: the module would not load
  message(STATUS "DSCSeg: Python bindings off in a sanitizer build")
  return()
endif()
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, which has numpy and meshio
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "DSCSeg: Python bindings off (pybind11 or Python 3 development files not found)")
  return()
endif()
add_subdirectory(Python)
