# Real-browser tests of the HTML pipeline stepper (src/trace/stepper_template.html): headless
# Chromium driven by playwright-core (npm ci in this folder; tools/dev runs it). Each test exits 77,
# reported as skipped, when node, /usr/bin/chromium or node_modules/playwright-core is missing.
#
#   trace.stepper_fixture         the template filled with fixture_trace.json (complete trace)
#   trace.stepper_fixture_capped  the same with fixture_trace_capped.json (recording limit hit,
#                                 frames for some primitives only)
#
# fixpipe_add_stepper_browser_test(NAME HTML_PATH DEPENDS_TEST) checks a page written by fixpipe's
# trace writer the same way; see below.

find_program(FIXPIPE_NODE NAMES node nodejs DOC "Node.js, for the browser test of the HTML stepper")

# The command that runs stepper_test.mjs on PAGE, or, without node, a command that says why it skips.
# (CMAKE_CURRENT_FUNCTION_LIST_DIR: this folder, also when called from another directory.)
function(_fixpipe_stepper_test_command out_var page screenshot)
  if(FIXPIPE_NODE)
    set(${out_var} ${FIXPIPE_NODE} ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/stepper_test.mjs ${page} ${screenshot} PARENT_SCOPE)
  else()
    set(${out_var} sh -c "echo 'SKIPPED: node (Node.js) was not found when CMake ran; install it (tools/dev does) and re-run cmake'; exit 77"
        PARENT_SCOPE)
  endif()
endfunction()

function(_fixpipe_stepper_test_properties name)
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS "trace;browser" TIMEOUT 120)
endfunction()

foreach(variant IN ITEMS "" _capped)
  set(name trace.stepper_fixture${variant})
  set(page ${CMAKE_CURRENT_BINARY_DIR}/stepper_fixture${variant}.html)
  set(screenshot ${CMAKE_CURRENT_BINARY_DIR}/stepper_fixture${variant}.png)
  if(FIXPIPE_NODE)
    # Fill the template at test time (the substitution the C++ writer does), then test the page.
    add_test(NAME ${name}
             COMMAND sh -c [["$1" "$2" "$3" "$4" "$5" && exec "$1" "$6" "$5" "$7"]] fill-and-test
                     ${FIXPIPE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/fill_template.mjs
                     ${PROJECT_SOURCE_DIR}/src/trace/stepper_template.html
                     ${CMAKE_CURRENT_SOURCE_DIR}/fixture_trace${variant}.json ${page}
                     ${CMAKE_CURRENT_SOURCE_DIR}/stepper_test.mjs ${screenshot})
  else()
    _fixpipe_stepper_test_command(run_test ${page} ${screenshot})
    add_test(NAME ${name} COMMAND ${run_test})
  endif()
  _fixpipe_stepper_test_properties(${name})
endforeach()

# fixpipe_add_stepper_browser_test(NAME HTML_PATH DEPENDS_TEST)
#   Registers test NAME: stepper_test.mjs on HTML_PATH, a page that the test DEPENDS_TEST writes.
#   DEPENDS_TEST becomes the setup of a fixture that NAME requires, so ctest runs it first (and
#   skips NAME if it fails). Call it after tests/CMakeLists.txt has added this folder, in the
#   directory that defines DEPENDS_TEST. The screenshot goes next to the page (NAME.png).
function(fixpipe_add_stepper_browser_test name html_path depends_test)
  get_filename_component(dir ${html_path} DIRECTORY)
  _fixpipe_stepper_test_command(run_test ${html_path} ${dir}/${name}.png)
  add_test(NAME ${name} COMMAND ${run_test})
  set_property(TEST ${depends_test} APPEND PROPERTY FIXTURES_SETUP ${depends_test}.html)
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED ${depends_test}.html)
  _fixpipe_stepper_test_properties(${name})
endfunction()
