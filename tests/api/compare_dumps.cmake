# api_matrix_bits: writes Mesa's matrix dump, then has fixpipe's matrix_dump compare itself with it.
# Usage: cmake -DOURS=<matrix_dump> -DMESA=<matrix_dump-mesa> -DDUMP=<file> -P compare_dumps.cmake
foreach(var OURS MESA DUMP)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "compare_dumps.cmake: -D${var}=... is required")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E env GALLIUM_DRIVER=llvmpipe GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 "${MESA}"
                OUTPUT_FILE "${DUMP}" RESULT_VARIABLE mesa_rc)
if(NOT mesa_rc EQUAL 0)
  file(REMOVE "${DUMP}")
  message(FATAL_ERROR "${MESA} failed (${mesa_rc})")
endif()
execute_process(COMMAND "${OURS}" "${DUMP}" RESULT_VARIABLE ours_rc)
if(NOT ours_rc EQUAL 0)
  message(FATAL_ERROR "fixpipe's matrices differ from Mesa's (see above; Mesa's dump: ${DUMP})")
endif()
