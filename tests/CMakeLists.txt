find_package(doctest REQUIRED)
include(doctest)

# Unit tests of the stages (C++, against the internals).
file(GLOB FIXPIPE_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(fixpipe-unit-tests ${FIXPIPE_UNIT_TESTS})
target_link_libraries(fixpipe-unit-tests PRIVATE fixpipe_internal doctest::doctest nlohmann_json::nlohmann_json)
# Export the GL entry points from the executable, as libfixpipe.so does, so that
# OSMesaGetProcAddress (a dynamic-symbol lookup) finds them in the statically linked tests too.
set_target_properties(fixpipe-unit-tests PROPERTIES ENABLE_EXPORTS ON)
doctest_discover_tests(fixpipe-unit-tests PROPERTIES LABELS unit)

# C programs against the public API only (GL/GLU/OSMesa), end to end.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/api/CMakeLists.txt)
  add_subdirectory(api)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/CMakeLists.txt)
  add_subdirectory(scenes)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/glut/CMakeLists.txt)
  add_subdirectory(glut)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/install/CMakeLists.txt)
  add_subdirectory(install)
endif()
add_subdirectory(trace_browser)  # the HTML stepper in headless Chromium (skips without node/chromium)
add_subdirectory(fuzz) # libFuzzer targets and their replay tests (tests/fuzz/CMakeLists.txt, docs/robustness.md)
add_subdirectory(trace)  # the tracer end to end: FIXPIPE_TRACE on unmodified programs, step mode
add_subdirectory(threads)  # rasterizer threads: identical output for 1, 2, 3 and 8 threads
add_subdirectory(valgrind)  # memcheck on the unit tests, API programs, threads and heightplot
