# dscseg_warnings(target): the project's warning set, kept clean.
function(dscseg_warnings target)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
  elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")  # the engine's fuzzing tree
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
  endif()
endfunction()
