# Runs COMMAND (a ;-list) and fails unless it exits with EXPECTED: ctest's WILL_FAIL accepts any failure,
# a crash included.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc STREQUAL EXPECTED)
  message(FATAL_ERROR "expected exit code ${EXPECTED}, got ${rc}\nstdout:\n${out}\nstderr:\n${err}")
endif()
