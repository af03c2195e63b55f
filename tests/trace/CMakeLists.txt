# The tracer end to end (docs/tracing.md): unmodified programs traced through FIXPIPE_TRACE, their
# traces checked against the schema and against the images the programs wrote, the HTML stepper
# opened in headless Chromium, and heightplot's step mode. (Unit tests: tests/unit/test_trace.cpp.)
add_executable(fixpipe-trace-check trace_check.cpp)
target_link_libraries(fixpipe-trace-check PRIVATE nlohmann_json::nlohmann_json fixpipe_stb)

set(TRACE_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${TRACE_OUT})

# trace_env_test(NAME PROG MORE_SPEC TRACE_FILE PIXELS [PNG file] [PNG_ENV var] [ARGS ...]); MORE_SPEC: the
# FIXPIPE_TRACE items after out=, each starting with | (written ; for the program)
function(trace_env_test name prog pixels_spec trace_file pixel_count)
  cmake_parse_arguments(T "" "PNG;PNG_ENV" "ARGS" ${ARGN})
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND} -DPROG=$<TARGET_FILE:${prog}> "-DARGS=${T_ARGS}"
                   "-DSPEC=out=${trace_file}${pixels_spec}" -DTRACE=${trace_file} -DCHECK=$<TARGET_FILE:fixpipe-trace-check>
                   -DPNG=${T_PNG} -DPNG_ENV=${T_PNG_ENV} -DPIXELS=${pixel_count}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_env_trace.cmake)
  set_tests_properties(${name} PROPERTIES LABELS trace TIMEOUT 120)
endfunction()

# An OSMesa C program (tests/api), unmodified: JSON.
if(TARGET api_end_to_end)
  trace_env_test(trace.env.osmesa_program api_end_to_end "|limit=200" ${TRACE_OUT}/api_end_to_end.json 0)
endif()
# heightplot through the environment, as any program: HTML, checked against its PNG.
trace_env_test(trace.env.heightplot heightplot "|pixel=320,240|pixel=200,150" ${TRACE_OUT}/heightplot.html 2
               PNG ${TRACE_OUT}/heightplot.png ARGS -o ${TRACE_OUT}/heightplot.png)
# A GLUT program (headless GLUT), unmodified: HTML, checked against its PNG, then in the browser.
if(TARGET glut-listing27_heightplot)
  trace_env_test(trace.env.glut_program glut-listing27_heightplot "|pixel=160,120|pixel=100,80|limit=300"
                 ${TRACE_OUT}/glut_listing27.html 2 PNG ${TRACE_OUT}/glut_listing27.png PNG_ENV FIXPIPE_GLUT_OUTPUT)
  if(COMMAND fixpipe_add_stepper_browser_test)
    fixpipe_add_stepper_browser_test(trace.browser.glut_program ${TRACE_OUT}/glut_listing27.html trace.env.glut_program)
  endif()
endif()
if(COMMAND fixpipe_add_stepper_browser_test)
  fixpipe_add_stepper_browser_test(trace.browser.heightplot ${TRACE_OUT}/heightplot.html trace.env.heightplot)
endif()

add_test(NAME trace.heightplot_step
         COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:heightplot> -DCHECK=$<TARGET_FILE:fixpipe-trace-check>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/step -P ${CMAKE_CURRENT_SOURCE_DIR}/run_step.cmake)
set_tests_properties(trace.heightplot_step PROPERTIES LABELS "trace;heightplot" TIMEOUT 120)
