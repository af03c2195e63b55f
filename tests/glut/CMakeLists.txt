# Tests of the headless GLUT library and GLU quadrics (fixpipe issue 7), label "glut".
#  - glut_behaviour: glutInit option stripping, FIXPIPE_GLUT_OUTPUT / FIXPIPE_GLUT_FRAMES, the
#    deterministic clock and callback order, the exit after the image, error exits.
#  - shape_check: geometry of the GLUT solids.
#  - quadric_stream: fixpipe's GLU quadrics against Mesa's libGLU, GL call for GL call.
#  - glut-<program>: complete GLUT programs (programs/*.c), each built unmodified against
#    fixpipe-glut and against fixpipe-glut-mesa; ctest runs both and compares the two PNGs at the
#    cross-check's default tolerance with fixpipe-compare --images (tools/compare).
#  - installed_pkgconfig: install, build a program with pkg-config fixpipe-glut(-mesa), compare.
if(NOT TARGET fixpipe-glut)
  return()
endif()

set(GLUT_TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${GLUT_TEST_OUT})

# ---- behaviour -------------------------------------------------------------------------------------
add_executable(glut_behaviour glut_behaviour.c)
target_link_libraries(glut_behaviour PRIVATE fixpipe-glut fixpipe_stb m)

function(glut_behaviour_test name)
  cmake_parse_arguments(T "" "EXPECT_RC;EXPECT_OUTPUT;OUTPUT_FILE;EXPECT_FILE" "ARGS;ENV;CHECK" ${ARGN})
  # Lists inside -D values keep their separators escaped through the list that builds the command.
  foreach(v ARGS ENV CHECK)
    string(REPLACE ";" "\\;" T_${v} "${T_${v}}")
  endforeach()
  set(defs -DPROG=$<TARGET_FILE:glut_behaviour> "-DARGS=${T_ARGS}" "-DENV=${T_ENV}" -DEXPECT_RC=${T_EXPECT_RC})
  if(DEFINED T_EXPECT_OUTPUT)
    list(APPEND defs "-DEXPECT_OUTPUT=${T_EXPECT_OUTPUT}")
  endif()
  if(DEFINED T_OUTPUT_FILE)
    list(APPEND defs -DOUTPUT_FILE=${T_OUTPUT_FILE} -DEXPECT_FILE=${T_EXPECT_FILE})
  endif()
  if(T_CHECK)
    list(APPEND defs "-DCHECK=${T_CHECK}")
  endif()
  add_test(NAME glut.behaviour.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_behaviour.cmake)
  set_tests_properties(glut.behaviour.${name} PROPERTIES LABELS glut)
endfunction()

glut_behaviour_test(args ARGS args EXPECT_RC 0 EXPECT_OUTPUT "PASSED: 0 failures")
# Four frames at 40 ms: a 30 ms timer fires before frame 1 (t=40) and re-arms for t=90, which fires
# before frame 3 (t=120); idle runs before frames 1-3; the last swap writes the image and exits,
# so nothing after it runs ('s' missing at the end).
glut_behaviour_test(frames_double ARGS frames ENV FIXPIPE_GLUT_FRAMES=4 FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/frames_double.png
  EXPECT_RC 0 OUTPUT_FILE ${GLUT_TEST_OUT}/frames_double.png EXPECT_FILE YES
  EXPECT_OUTPUT "reshape=1 visible=1 display=4 idle=3 timer=2 elapsed=120 order=RVDsTIDsIDsTID timers_at=40,120,0"
  CHECK $<TARGET_FILE:glut_behaviour> check-png ${GLUT_TEST_OUT}/frames_double.png 24 10 0 255 0 255 255 0 0 255)
# Single buffered: the image is written when display returns.
glut_behaviour_test(frames_single ARGS frames single ENV FIXPIPE_GLUT_FRAMES=2 FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/frames_single.png
  EXPECT_RC 0 OUTPUT_FILE ${GLUT_TEST_OUT}/frames_single.png EXPECT_FILE YES
  EXPECT_OUTPUT "display=2 idle=1 timer=1 elapsed=40 order=RVDsTIDs "
  CHECK $<TARGET_FILE:glut_behaviour> check-png ${GLUT_TEST_OUT}/frames_single.png 24 10 0 255 0 255 255 0 0 255)
# FIXPIPE_GLUT_FRAME_MS changes the clock step.
glut_behaviour_test(frame_ms ARGS frames ENV FIXPIPE_GLUT_FRAMES=3 FIXPIPE_GLUT_FRAME_MS=100 FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/frame_ms.png
  EXPECT_RC 0 OUTPUT_FILE ${GLUT_TEST_OUT}/frame_ms.png EXPECT_FILE YES
  EXPECT_OUTPUT "display=3 idle=2 timer=2 elapsed=200 order=RVDsTIDsTID timers_at=100,200,0")
# Without FIXPIPE_GLUT_OUTPUT the image is <program name>.png in the working directory.
glut_behaviour_test(default_output ARGS frames ENV FIXPIPE_GLUT_OUTPUT= EXPECT_RC 0
  OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/glut_behaviour.png EXPECT_FILE YES)
# Error exits: status 1, a message, no image.
glut_behaviour_test(bad_frames ARGS frames ENV FIXPIPE_GLUT_FRAMES=two FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/bad_frames.png
  EXPECT_RC 1 EXPECT_OUTPUT "FIXPIPE_GLUT_FRAMES='two': expected an integer >= 1"
  OUTPUT_FILE ${GLUT_TEST_OUT}/bad_frames.png EXPECT_FILE NO)
glut_behaviour_test(zero_frames ARGS frames ENV FIXPIPE_GLUT_FRAMES=0 FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/zero_frames.png
  EXPECT_RC 1 EXPECT_OUTPUT "expected an integer >= 1" OUTPUT_FILE ${GLUT_TEST_OUT}/zero_frames.png EXPECT_FILE NO)
glut_behaviour_test(bad_geometry ARGS frames -geometry 12by7 ENV FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/bad_geometry.png
  EXPECT_RC 1 EXPECT_OUTPUT "-geometry '12by7': expected WxH" OUTPUT_FILE ${GLUT_TEST_OUT}/bad_geometry.png EXPECT_FILE NO)
glut_behaviour_test(missing_display_name ARGS frames -display EXPECT_RC 1 EXPECT_OUTPUT "follow -display with a display name")
glut_behaviour_test(no_display_callback ARGS nodisplay ENV FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/nodisplay.png
  EXPECT_RC 1 EXPECT_OUTPUT "no display callback registered for window 1"
  OUTPUT_FILE ${GLUT_TEST_OUT}/nodisplay.png EXPECT_FILE NO)
glut_behaviour_test(unwritable_output ARGS frames ENV FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/no-such-dir/x.png
  EXPECT_RC 1 EXPECT_OUTPUT "cannot write .*no-such-dir/x.png.tmp-")
# -geometry is accepted; the program's own glutInitWindowSize after glutInit wins (as in GLUT).
glut_behaviour_test(geometry ARGS frames -geometry 40x30+2+3 ENV FIXPIPE_GLUT_OUTPUT=${GLUT_TEST_OUT}/geometry.png
  EXPECT_RC 0 OUTPUT_FILE ${GLUT_TEST_OUT}/geometry.png EXPECT_FILE YES
  CHECK $<TARGET_FILE:glut_behaviour> check-png ${GLUT_TEST_OUT}/geometry.png 24 10 0 255 0 255 255 0 0 255)

# ---- Geometry of the GLUT solids (winding, outward normals, closed volume) ------------------------------
add_executable(shape_check shape_check.c)
set_target_properties(shape_check PROPERTIES ENABLE_EXPORTS ON) # its glBegin/glVertex3d/... are what the shapes call
target_link_libraries(shape_check PRIVATE fixpipe-glut m)
add_test(NAME glut.shape_check COMMAND shape_check)
set_tests_properties(glut.shape_check PROPERTIES LABELS glut)

# ---- GLU quadrics against Mesa's libGLU ----------------------------------------------------------------
pkg_check_modules(FIXPIPE_GLUT_TEST_GLU IMPORTED_TARGET glu)
if(FIXPIPE_GLUT_TEST_GLU_FOUND)
  add_executable(quadric_stream quadric_stream.c glu_quadric_renamed.cpp)
  # The program's own glBegin/glVertex3f/... must be what libGLU calls.
  set_target_properties(quadric_stream PROPERTIES ENABLE_EXPORTS ON)
  target_include_directories(quadric_stream PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(quadric_stream PRIVATE PkgConfig::FIXPIPE_GLUT_TEST_GLU)
  add_test(NAME glut.quadric_stream COMMAND quadric_stream)
  set_tests_properties(glut.quadric_stream PROPERTIES LABELS glut PASS_REGULAR_EXPRESSION " 0 mismatches")
endif()

# ---- Complete GLUT programs, fixpipe vs Mesa ----------------------------------------------------------------
# glut_program(NAME [FRAMES n] [ARGS ...] [DISABLED "reason"])
function(glut_program name)
  cmake_parse_arguments(P "" "FRAMES;DISABLED" "ARGS" ${ARGN})
  add_executable(glut-${name} programs/${name}.c)
  target_link_libraries(glut-${name} PRIVATE fixpipe-glut m)
  if(P_DISABLED)
    # It cannot link against today's libfixpipe: not part of the default build.
    set_target_properties(glut-${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
  if(NOT TARGET fixpipe-glut-mesa)
    return()
  endif()
  add_executable(glut-${name}-mesa programs/${name}.c)
  target_link_libraries(glut-${name}-mesa PRIVATE fixpipe-glut-mesa m)
  add_test(NAME glut.program.${name}
           COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DFIXPIPE_PROG=$<TARGET_FILE:glut-${name}>
                   -DMESA_PROG=$<TARGET_FILE:glut-${name}-mesa> -DCOMPARE=$<TARGET_FILE:fixpipe-compare>
                   -DOUT_DIR=${GLUT_TEST_OUT} -DFRAMES=${P_FRAMES} "-DARGS=${P_ARGS}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_compare.cmake)
  set_tests_properties(glut.program.${name} PROPERTIES LABELS glut)
  if(P_DISABLED)
    set_tests_properties(glut.program.${name} PROPERTIES DISABLED ON)
    message(STATUS "glut.program.${name} disabled: ${P_DISABLED}")
  endif()
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/programs.cmake)

# ---- Installed: pkg-config fixpipe-glut / fixpipe-glut-mesa ----------------------------------------------------
set(GLUT_INSTALL_MESA OFF)
if(TARGET fixpipe-glut-mesa)
  set(GLUT_INSTALL_MESA ON)
endif()
add_test(NAME glut.installed_pkgconfig
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-prefix
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/programs/listing27_heightplot.c
                 -DCOMPARE=$<TARGET_FILE:fixpipe-compare> -DCC=${CMAKE_C_COMPILER} -DMESA=${GLUT_INSTALL_MESA}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install.cmake)
set_tests_properties(glut.installed_pkgconfig PROPERTIES LABELS glut RUN_SERIAL ON)
