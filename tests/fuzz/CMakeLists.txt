# Fuzz targets (docs/robustness.md "Fuzzing").
#
#   every build        fuzz-replay-<target>: the target's LLVMFuzzerTestOneInput with a main that runs
#                      every file of corpus/<target> (the seeds) and regressions/<target> (one file per
#                      finding); ctest fuzz.replay.<target>, label "fuzz"
#   FIXPIPE_BUILD_FUZZERS=ON (clang only)
#                      fuzz-<target>: the same linked with libFuzzer (-fsanitize=fuzzer,address,undefined);
#                      the code under test should be compiled with -fsanitize=fuzzer-no-link,address,undefined
#                      (tools/dev fuzz configures build-fuzz/ that way)
option(FIXPIPE_BUILD_FUZZERS "Build the libFuzzer targets (clang only; see docs/robustness.md)" OFF)
if(FIXPIPE_BUILD_FUZZERS AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FIXPIPE_BUILD_FUZZERS=ON needs clang for libFuzzer, but the C++ compiler is "
                      "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a separate build directory with "
                      "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++, or run `tools/dev fuzz TARGET SECONDS`.")
endif()

# name | sources | libraries | compile definitions
set(FIXPIPE_FUZZ_TARGETS
  "gl_stream|gl_stream.cpp|fixpipe_internal|"
  "trace_writer|gl_stream.cpp|fixpipe_internal|FIXPIPE_FUZZ_TRACE"
  "data_csv|data_loader.cpp|heightplot_core|FIXPIPE_FUZZ_FORMAT_CSV"
  "data_pgm|data_loader.cpp|heightplot_core|FIXPIPE_FUZZ_FORMAT_PGM"
  "data_png|data_loader.cpp|heightplot_core|FIXPIPE_FUZZ_FORMAT_PNG"
  "data_npy|data_loader.cpp|heightplot_core|FIXPIPE_FUZZ_FORMAT_NPY"
  "expression|expression.cpp|heightplot_core|")

foreach(entry IN LISTS FIXPIPE_FUZZ_TARGETS)
  string(REPLACE "|" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 source)
  list(GET fields 2 library)
  list(LENGTH fields nfields)
  set(definition "")
  if(nfields GREATER 3)
    list(GET fields 3 definition)
  endif()

  add_executable(fuzz-replay-${name} ${source} replay_main.cpp)
  target_link_libraries(fuzz-replay-${name} PRIVATE ${library})
  if(definition)
    target_compile_definitions(fuzz-replay-${name} PRIVATE ${definition})
  endif()
  add_test(NAME fuzz.replay.${name}
           COMMAND fuzz-replay-${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.replay.${name} PROPERTIES LABELS fuzz)

  if(FIXPIPE_BUILD_FUZZERS)
    add_executable(fuzz-${name} ${source})
    target_link_libraries(fuzz-${name} PRIVATE ${library})
    if(definition)
      target_compile_definitions(fuzz-${name} PRIVATE ${definition})
    endif()
    target_compile_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz-${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz-${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endif()
endforeach()
