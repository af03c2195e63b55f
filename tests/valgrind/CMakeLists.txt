# Memory checking with valgrind (issue 11): the unit tests, the C API programs, several contexts on
# several threads, and heightplot, each under memcheck with leak checking; any error, or a leak
# definitely lost, fails the test. (ASan/LSan cover the whole suite in `tools/dev test --asan`;
# valgrind also sees uninitialized reads, which ASan does not.) tools/dev installs valgrind.
find_program(FIXPIPE_VALGRIND valgrind)
if(NOT FIXPIPE_VALGRIND)
  message(STATUS "valgrind not found: the valgrind.* tests are not registered (tools/dev installs it)")
  return()
endif()
set(FIXPIPE_MEMCHECK ${FIXPIPE_VALGRIND} -q --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite
    --show-leak-kinds=definite)
function(valgrind_test name)
  add_test(NAME valgrind.${name} COMMAND ${FIXPIPE_MEMCHECK} ${ARGN})
  set_tests_properties(valgrind.${name} PROPERTIES LABELS valgrind TIMEOUT 900)
endfunction()
valgrind_test(unit_tests $<TARGET_FILE:fixpipe-unit-tests>)
valgrind_test(api_end_to_end $<TARGET_FILE:api_end_to_end>)
valgrind_test(api_errors $<TARGET_FILE:api_errors>)
valgrind_test(api_queries $<TARGET_FILE:api_queries>)
valgrind_test(threads_multi_context $<TARGET_FILE:threads_multi_context>)
set_tests_properties(valgrind.threads_multi_context PROPERTIES ENVIRONMENT FIXPIPE_THREADS=2)
valgrind_test(heightplot $<TARGET_FILE:heightplot> --figure 2.6 -o ${CMAKE_CURRENT_BINARY_DIR}/heightplot-2.6.png)
