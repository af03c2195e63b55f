# The issue's "done when": install the build tree to a scratch prefix, build an unmodified GLUT
# program with `cc prog.c $(pkg-config --cflags --libs fixpipe-glut)` (and fixpipe-glut-mesa), run
# both headless and compare their PNGs at the default tolerance.
# -D: BUILD_DIR, PREFIX, SOURCE, COMPARE, CC, MESA (ON/OFF)
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${err}")
endif()
set(ENV{PKG_CONFIG_PATH} ${PREFIX}/lib/pkgconfig)
set(variants fixpipe-glut)
if(MESA)
  list(APPEND variants fixpipe-glut-mesa)
endif()
foreach(v ${variants})
  execute_process(COMMAND pkg-config --cflags --libs ${v} RESULT_VARIABLE rc OUTPUT_VARIABLE flags ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pkg-config ${v}: ${err}")
  endif()
  separate_arguments(flags UNIX_COMMAND "${flags}")
  execute_process(COMMAND ${CC} ${SOURCE} -o ${PREFIX}/prog-${v} ${flags} -lm -Wl,-rpath,${PREFIX}/lib
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "compiling against ${v} failed:\n${out}${err}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env FIXPIPE_GLUT_OUTPUT=${PREFIX}/${v}.png GALLIUM_DRIVER=llvmpipe
                          GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 ${PREFIX}/prog-${v}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${PREFIX}/${v}.png)
    message(FATAL_ERROR "the program built against ${v} failed (${rc}) or wrote no image:\n${out}${err}")
  endif()
endforeach()
if(MESA)
  execute_process(COMMAND ${COMPARE} --images ${PREFIX}/fixpipe-glut-mesa.png ${PREFIX}/fixpipe-glut.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed fixpipe-glut and fixpipe-glut-mesa pictures differ")
  endif()
endif()
