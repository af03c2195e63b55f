# Developer tools. tools/compare: the Mesa cross-check (fixpipe-compare, the scene runners, the
# framebuffer capture library).
add_subdirectory(compare)
# tools/bench: the benchmark suite against Mesa (fixpipe-bench, fixpipe-bench-mesa, run_bench.sh).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
