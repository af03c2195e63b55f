# The benchmark suite against Mesa (fixpipe issue 10); docs/benchmarks.md has the results.
#   fixpipe-bench        the GL workloads W2..W7 (bench_workloads.c) on fixpipe
#   fixpipe-bench-mesa   the same source on Mesa's libOSMesa + libGLU (system headers), when found
#   run_bench.sh         the driver: runs both builds alternately, plus W1 (heightplot vs
#                        heightplot-mesa as whole processes), and writes a Markdown table and JSON
# `cmake --build <dir> --target bench` runs the full suite (a few minutes); ctest -L bench runs a
# smoke test (every workload once, tiny size, fixpipe only, no timing assertion).

add_executable(fixpipe-bench bench_workloads.c)
target_link_libraries(fixpipe-bench PRIVATE fixpipe m)
target_compile_definitions(fixpipe-bench PRIVATE _POSIX_C_SOURCE=200809L)

set(FIXPIPE_BENCH_MESA "")
if(OSMESA_FOUND)
  pkg_check_modules(FIXPIPE_BENCH_GLU IMPORTED_TARGET glu)
  if(FIXPIPE_BENCH_GLU_FOUND)
    add_executable(fixpipe-bench-mesa bench_workloads.c)
    target_link_libraries(fixpipe-bench-mesa PRIVATE PkgConfig::OSMESA PkgConfig::FIXPIPE_BENCH_GLU m)
    target_compile_definitions(fixpipe-bench-mesa PRIVATE _POSIX_C_SOURCE=200809L)
    set(FIXPIPE_BENCH_MESA "$<TARGET_FILE:fixpipe-bench-mesa>")
  else()
    message(STATUS "Mesa GLU (pkg-config glu) not found: fixpipe-bench-mesa is not built")
  endif()
endif()

set(FIXPIPE_BENCH_HEIGHTPLOT_MESA "")
if(TARGET heightplot-mesa)
  set(FIXPIPE_BENCH_HEIGHTPLOT_MESA "$<TARGET_FILE:heightplot-mesa>")
endif()

set(FIXPIPE_BENCH_ARGS
  --bench $<TARGET_FILE:fixpipe-bench> --heightplot $<TARGET_FILE:heightplot>
  --bench-mesa "${FIXPIPE_BENCH_MESA}" --heightplot-mesa "${FIXPIPE_BENCH_HEIGHTPLOT_MESA}")

add_custom_target(bench
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.sh ${FIXPIPE_BENCH_ARGS}
          --out ${CMAKE_CURRENT_BINARY_DIR}/results
  DEPENDS fixpipe-bench heightplot
  USES_TERMINAL VERBATIM)
if(TARGET fixpipe-bench-mesa)
  add_dependencies(bench fixpipe-bench-mesa)
endif()
if(TARGET heightplot-mesa)
  add_dependencies(bench heightplot-mesa)
endif()

if(FIXPIPE_BUILD_TESTS)
  add_test(NAME bench.smoke
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.sh --smoke
                   --bench $<TARGET_FILE:fixpipe-bench> --heightplot $<TARGET_FILE:heightplot>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/smoke)
  set_tests_properties(bench.smoke PROPERTIES LABELS bench)
endif()
