# Fuzz targets over the image readers and over the DSC engine.
#  - Always: each target built with ReplayMain.cxx, and CTest runs the seed inputs and
#    every input that once failed (regressions/) through it. A finding becomes a
#    regression input together with its fix.
#  - With -DDSCSEG_BUILD_FUZZERS=ON (a tree of its own, .ci/sanitize): libFuzzer
#    executables, and CTest also fuzzes each for DSCSEG_FUZZ_SECONDS (ctest -R '^Fuzz';
#    only the fuzz targets are built there: every object carries coverage hooks that
#    only libFuzzer defines). By hand, longer:
#      build-fuzz/bin/ImageReaderFuzzer -max_total_time=3600 -timeout=10 WORKDIR Testing/Fuzz/seeds/ImageReaderFuzzer
set(DSCSEG_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs in the CTest fuzzing tests")

set(fuzz_libs_ImageReaderFuzzer dscio)
set(fuzz_libs_MeshOperationsFuzzer dscmesh)
foreach(target ImageReaderFuzzer MeshOperationsFuzzer)
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  if(DSCSEG_BUILD_FUZZERS)
    add_executable(${target} ${target}.cxx FloatCompareHooks.cxx)
    target_link_libraries(${target} PRIVATE ${DSCSEG_LIBFUZZER})  # its main() drives the target
  else()
    add_executable(${target} ${target}.cxx ReplayMain.cxx)
  endif()
  target_link_libraries(${target} PRIVATE ${fuzz_libs_${target}})
  dscseg_warnings(${target})

  set(inputs ${seeds})
  if(EXISTS ${regressions})
    list(APPEND inputs ${regressions})
  endif()
  if(DSCSEG_BUILD_FUZZERS)
    add_test(NAME FuzzReplay.${target} COMMAND ${target} -runs=0 ${inputs})
    # New inputs go to a work corpus in the build tree, never into the sources.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${target})
    file(MAKE_DIRECTORY ${work})
    add_test(NAME Fuzz.${target}
             COMMAND ${target} -max_total_time=${DSCSEG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -use_value_profile=1
                     -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${target}- ${work} ${inputs})
    set_tests_properties(Fuzz.${target} PROPERTIES TIMEOUT 900)
  else()
    add_test(NAME FuzzReplay.${target} COMMAND ${target} ${inputs})
  endif()
endforeach()
