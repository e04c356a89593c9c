# step(COMMAND...): runs one command of a ctest script; stops the script with its output
# when it fails. Sets last_output to what it printed.
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()
