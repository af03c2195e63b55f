# One GLUT program, built against fixpipe-glut and fixpipe-glut-mesa: run both (headless, each
# writes its PNG through FIXPIPE_GLUT_OUTPUT), then compare Mesa's image (reference) with
# fixpipe's at the default tolerance of the cross-check (fixpipe-compare --images).
# -D: NAME, FIXPIPE_PROG, MESA_PROG, COMPARE, OUT_DIR, FRAMES (optional), ARGS (optional, ;-list)
file(MAKE_DIRECTORY ${OUT_DIR})
set(fp_png ${OUT_DIR}/${NAME}-fixpipe.png)
set(mesa_png ${OUT_DIR}/${NAME}-mesa.png)
file(REMOVE ${fp_png} ${mesa_png} ${OUT_DIR}/${NAME}-diff.png)
set(frames_env "")
if(DEFINED FRAMES AND NOT FRAMES STREQUAL "")
  set(frames_env FIXPIPE_GLUT_FRAMES=${FRAMES})
endif()

foreach(side fixpipe mesa)
  if(side STREQUAL "fixpipe")
    set(prog ${FIXPIPE_PROG})
    set(png ${fp_png})
    set(extra "")
  else()
    set(prog ${MESA_PROG})
    set(png ${mesa_png})
    set(extra GALLIUM_DRIVER=llvmpipe GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env FIXPIPE_GLUT_OUTPUT=${png} ${frames_env} ${extra} ${prog} ${ARGS}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NAME} (${side}) exited with '${rc}'\n${out}${err}")
  endif()
  if(NOT EXISTS ${png})
    message(FATAL_ERROR "${NAME} (${side}) exited 0 but wrote no ${png}\n${out}${err}")
  endif()
endforeach()

execute_process(COMMAND ${COMPARE} --images ${mesa_png} ${fp_png} --heatmap ${OUT_DIR}/${NAME}-diff.png
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NAME}: fixpipe's image differs from Mesa's beyond the default tolerance (see ${OUT_DIR})")
endif()
