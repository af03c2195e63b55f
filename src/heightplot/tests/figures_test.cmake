# Figure cross-check, run by ctest as
#   cmake -DEXE=<heightplot> -DMESA=<heightplot-mesa> -DCOMPARE=<heightplot-png-compare>
#         -DFIGURE=<n> -DWORK=<scratch dir> -P figures_test.cmake
# or with -DFIGURE=<name> -DARGS=<options, separated by |> for other option combinations.
# Renders with both builds (RGBA, so that coverage can be compared) and compares them at the default
# tolerance (heightplot-png-compare). Mesa runs as llvmpipe with the sse4.1 override.
foreach(var EXE MESA COMPARE FIGURE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "figures_test.cmake: -D${var}=... is required")
  endif()
endforeach()
if(DEFINED ARGS)
  string(REPLACE "|" ";" options "${ARGS}")
else()
  set(options --figure ${FIGURE})
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${EXE}" ${options} --keep-alpha -o "${WORK}/fixpipe.png" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "heightplot ${options} exited ${rc}: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env GALLIUM_DRIVER=llvmpipe GALLIUM_OVERRIDE_CPU_CAPS=sse4.1
                        "${MESA}" ${options} --keep-alpha -o "${WORK}/mesa.png" RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "heightplot-mesa ${options} exited ${rc}: ${err}")
endif()
execute_process(COMMAND "${COMPARE}" "${WORK}/mesa.png" "${WORK}/fixpipe.png" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "figure ${FIGURE}: fixpipe differs from Mesa beyond the default tolerance (images kept in ${WORK})")
endif()
file(REMOVE_RECURSE "${WORK}")
