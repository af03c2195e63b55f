# The Mesa cross-check tests (label "scenes"). The scene runners and fixpipe-compare are built in
# tools/compare; see docs/cross-check.md.
#
#   compare_metrics_selftest      the metrics on synthetic images with known differences
#   scene_suite_matches_manifest  every scene has a reference image of the right size, and vice versa
#   scene_<name>                  fixpipe's rendering of <name> vs reference_images/<name>.png (no Mesa needed)
#   mesa_live_suite               (libOSMesa installed) both builds live over the whole suite
#   mesa_random_triangles_300     (libOSMesa installed) the issue-2 check: identical coverage, colours within 1
#   mesa_self_check               (libOSMesa installed) Mesa against Mesa: must be exactly zero everywhere
#   compare_program_*             fixpipe-compare --program on a sample program and on bad input

set(FIXPIPE_COMPARE_SRC ${PROJECT_SOURCE_DIR}/tools/compare)
add_executable(fixpipe-compare-selftest compare_selftest.cpp
  ${FIXPIPE_COMPARE_SRC}/image.cpp ${FIXPIPE_COMPARE_SRC}/metrics.cpp ${FIXPIPE_COMPARE_SRC}/json.cpp)
target_include_directories(fixpipe-compare-selftest PRIVATE ${FIXPIPE_COMPARE_SRC})
target_link_libraries(fixpipe-compare-selftest PRIVATE fixpipe_stb doctest::doctest)
add_test(NAME compare_metrics_selftest COMMAND fixpipe-compare-selftest
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

set(FIXPIPE_REFERENCES ${PROJECT_SOURCE_DIR}/reference_images)
set(FIXPIPE_COMPARE_ARGS --fixpipe-scenes $<TARGET_FILE:fixpipe-scenes> --references ${FIXPIPE_REFERENCES})
set(FIXPIPE_SCENE_TESTS compare_metrics_selftest)

add_test(NAME scene_suite_matches_manifest
         COMMAND fixpipe-compare --check-manifest ${FIXPIPE_COMPARE_ARGS})
list(APPEND FIXPIPE_SCENE_TESTS scene_suite_matches_manifest)

# One test per scene of the manifest (re-read when the manifest changes).
set(FIXPIPE_MANIFEST ${FIXPIPE_REFERENCES}/manifest.json)
if(EXISTS ${FIXPIPE_MANIFEST})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FIXPIPE_MANIFEST})
  file(READ ${FIXPIPE_MANIFEST} FIXPIPE_MANIFEST_TEXT)
  string(JSON FIXPIPE_SCENE_COUNT LENGTH "${FIXPIPE_MANIFEST_TEXT}" scenes)
  math(EXPR FIXPIPE_SCENE_LAST "${FIXPIPE_SCENE_COUNT} - 1")
  foreach(i RANGE ${FIXPIPE_SCENE_LAST})
    string(JSON name GET "${FIXPIPE_MANIFEST_TEXT}" scenes ${i} name)
    add_test(NAME scene_${name}
             COMMAND fixpipe-compare --against-references --scene ${name} ${FIXPIPE_COMPARE_ARGS}
                     --out ${CMAKE_CURRENT_BINARY_DIR}/against-references/${name})
    list(APPEND FIXPIPE_SCENE_TESTS scene_${name})
  endforeach()
else()
  message(WARNING "${FIXPIPE_MANIFEST} missing: no per-scene reference tests (fixpipe-compare --update-references)")
endif()

if(OSMESA_FOUND)
  pkg_check_modules(FIXPIPE_MESA_GLU_T QUIET glu)
endif()
if(OSMESA_FOUND AND FIXPIPE_MESA_GLU_T_FOUND)
  set(FIXPIPE_LIVE_ARGS ${FIXPIPE_COMPARE_ARGS} --mesa-scenes $<TARGET_FILE:fixpipe-scenes-mesa>)
  # Live: both builds over the whole suite, manifest tolerances; prints a NOTICE when the installed
  # Mesa is not the one the references were made with.
  add_test(NAME mesa_live_suite COMMAND fixpipe-compare ${FIXPIPE_LIVE_ARGS} --out ${CMAKE_CURRENT_BINARY_DIR}/live)
  # Issue 2's acceptance check: identical coverage and every channel within 1 level, no exceptions.
  add_test(NAME mesa_random_triangles_300
           COMMAND fixpipe-compare ${FIXPIPE_LIVE_ARGS} --scene random_triangles_300
                   --max-diff 1 --max-share-over1 0 --max-coverage-mismatches 0
                   --out ${CMAKE_CURRENT_BINARY_DIR}/live-random_triangles_300)
  # The harness itself: Mesa on both sides (the "fixpipe" side inherits the test's GALLIUM variables)
  # must give zero difference on every scene.
  add_test(NAME mesa_self_check
           COMMAND fixpipe-compare --fixpipe-scenes $<TARGET_FILE:fixpipe-scenes-mesa>
                   --mesa-scenes $<TARGET_FILE:fixpipe-scenes-mesa> --references ${FIXPIPE_REFERENCES}
                   --max-diff 0 --max-share-over1 0 --max-coverage-mismatches 0
                   --out ${CMAKE_CURRENT_BINARY_DIR}/mesa-self-check)
  set_tests_properties(mesa_self_check PROPERTIES
                       ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;GALLIUM_OVERRIDE_CPU_CAPS=sse4.1")
  # --program on a plain OSMesa program (tests/scenes/programs/, written like a user's program).
  add_test(NAME compare_program_sample
           COMMAND fixpipe-compare --program ${CMAKE_CURRENT_SOURCE_DIR}/programs/gradient_fan.c
                   --out ${CMAKE_CURRENT_BINARY_DIR}/program-sample -- 96 80)
  # A GLUT program (the book's Listing 2.7 structure) through fixpipe-glut and fixpipe-glut-mesa.
  if(TARGET fixpipe-glut AND TARGET fixpipe-glut-mesa)
    add_test(NAME compare_program_glut
             COMMAND fixpipe-compare --program ${PROJECT_SOURCE_DIR}/tests/glut/programs/listing27_heightplot.c
                     --out ${CMAKE_CURRENT_BINARY_DIR}/program-glut)
    set_tests_properties(compare_program_glut PROPERTIES LABELS "scenes;mesa;glut" TIMEOUT 300)
  endif()
  # The capture library against the program's own dump of its buffer (ARGB, row length > width,
  # Y_UP off): identical pixels on both libraries.
  add_test(NAME compare_program_capture_formats
           COMMAND fixpipe-compare --program ${CMAKE_CURRENT_SOURCE_DIR}/programs/capture_formats.c
                   --out ${CMAKE_CURRENT_BINARY_DIR}/program-capture)
  set(FIXPIPE_CAPTURE_OUT ${CMAKE_CURRENT_BINARY_DIR}/program-capture)
  foreach(impl mesa fixpipe)
    add_test(NAME compare_program_capture_${impl}_exact
             COMMAND fixpipe-compare --images ${FIXPIPE_CAPTURE_OUT}/run-${impl}/out.ppm
                     ${FIXPIPE_CAPTURE_OUT}/program-${impl}.png --max-diff 0 --max-share-over1 0)
    set_tests_properties(compare_program_capture_${impl}_exact PROPERTIES DEPENDS compare_program_capture_formats)
    list(APPEND FIXPIPE_SCENE_TESTS compare_program_capture_${impl}_exact)
  endforeach()
  # Bad input: a clear message and exit status 2 (checked by expect_failure.cmake).
  add_test(NAME compare_program_compile_error
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_REGEX=compiling .*bad_compile.c against mesa failed"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake --
                   $<TARGET_FILE:fixpipe-compare> --program ${CMAKE_CURRENT_SOURCE_DIR}/programs/bad_compile.c
                   --out ${CMAKE_CURRENT_BINARY_DIR}/program-bad-compile)
  add_test(NAME compare_program_crash
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_REGEX=built against mesa failed: killed by signal 11"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake --
                   $<TARGET_FILE:fixpipe-compare> --program ${CMAKE_CURRENT_SOURCE_DIR}/programs/crash.c
                   --out ${CMAKE_CURRENT_BINARY_DIR}/program-crash)
  list(APPEND FIXPIPE_SCENE_TESTS mesa_live_suite mesa_random_triangles_300 mesa_self_check compare_program_sample
       compare_program_capture_formats compare_program_compile_error compare_program_crash)
endif()

add_test(NAME compare_program_missing_file
         COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=2 "-DEXPECT_REGEX=program source '.*no-such-program.c' not found"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake --
                 $<TARGET_FILE:fixpipe-compare> --program ${CMAKE_CURRENT_SOURCE_DIR}/programs/no-such-program.c
                 --out ${CMAKE_CURRENT_BINARY_DIR}/program-missing)
list(APPEND FIXPIPE_SCENE_TESTS compare_program_missing_file)

set_tests_properties(${FIXPIPE_SCENE_TESTS} PROPERTIES LABELS "scenes")
