# Runs ARGS (a ;-list) and checks the exit code is CODE and that stderr is exactly one line
# matching MATCH: bad input gets one clear message, never a crash or a silent success.
separate_arguments(command UNIX_COMMAND "${ARGS}")
execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 30)
string(STRIP "${err}" err)
if(NOT rc STREQUAL "${CODE}")
  message(FATAL_ERROR "expected exit code ${CODE}, got '${rc}'\nstderr: ${err}")
endif()
if(NOT err MATCHES "${MATCH}")
  message(FATAL_ERROR "stderr does not match '${MATCH}':\n${err}")
endif()
if(ONE_LINE AND err MATCHES "\n")
  message(FATAL_ERROR "expected a one-line message, got:\n${err}")
endif()
message(STATUS "ok: ${err}")
