# cmake -DCOMMAND="prog;arg;..." -DEXPECTED=N -DCONTAINS=text [-DREFUSES=text] -P expect_exit.cmake: runs the
# command and fails unless it exits with N and its output contains the text (and not REFUSES' text; a crash
# or another code is a failure).
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc STREQUAL "${EXPECTED}")
  message(FATAL_ERROR "exit ${rc}, expected ${EXPECTED}:\n${out}")
endif()
if(DEFINED CONTAINS AND NOT out MATCHES "${CONTAINS}")
  message(FATAL_ERROR "output lacks '${CONTAINS}':\n${out}")
endif()
if(DEFINED REFUSES AND out MATCHES "${REFUSES}")
  message(FATAL_ERROR "output holds '${REFUSES}':\n${out}")
endif()
