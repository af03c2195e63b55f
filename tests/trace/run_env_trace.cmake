# An unmodified program traced through the environment: FIXPIPE_TRACE=SPEC PROG ARGS, then the
# trace checked (fixpipe-trace-check schema) against the PNG the program wrote, if any.
# -D: PROG, ARGS (;-list), SPEC (items separated by |), TRACE (the out= file), CHECK, PNG (optional), PNG_ENV (optional:
#     the variable that tells the program where to write PNG, e.g. FIXPIPE_GLUT_OUTPUT), PIXELS
# SPEC separates its items with | (a ; would split the CMake argument); the program sees ;.
file(REMOVE ${TRACE})
string(REPLACE "|" ";" spec "${SPEC}")
set(ENV{FIXPIPE_TRACE} "${spec}")
if(DEFINED PNG_ENV AND NOT PNG_ENV STREQUAL "")
  set(ENV{${PNG_ENV}} "${PNG}")
endif()
execute_process(COMMAND ${PROG} ${ARGS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROG} exited with '${rc}' under FIXPIPE_TRACE\n${out}${err}")
endif()
if(NOT EXISTS ${TRACE})
  message(FATAL_ERROR "FIXPIPE_TRACE=${SPEC}: no ${TRACE} was written\n${out}${err}")
endif()
set(check_args schema ${TRACE} --pixels ${PIXELS})
if(DEFINED PNG AND NOT PNG STREQUAL "")
  list(APPEND check_args --png ${PNG})
endif()
execute_process(COMMAND ${CHECK} ${check_args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the trace failed its check:\n${out}${err}")
endif()
message(STATUS "${out}")
