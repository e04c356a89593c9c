# dscseg_library(<target> <Name>): a library of Modules/ as other projects see it: the
# alias DSCSeg::<Name> (also inside this tree), its include/ folder on the build and the
# install interface, the library and its headers installed, and the target in the
# DSCSegTargets export set that DSCSegConfig.cmake loads.
include(GNUInstallDirs)
set(DSCSEG_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/dscseg)
set(DSCSEG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/DSCSeg)

function(dscseg_library target name)
  add_library(DSCSeg::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")  # header-only (the ITK filter)
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${DSCSEG_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT DSCSegTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${DSCSEG_INSTALL_INCLUDEDIR})
endfunction()
