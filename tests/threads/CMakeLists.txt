# Rasterizer threads (raster/thread_pool.hpp, raster/scene.hpp): output identical for any
# thread count; several contexts drawing on several threads at once (also run under ThreadSanitizer
# by `tools/dev test --tsan`, label "threads").
# (fixpipe-scenes is defined in tools/compare, added after tests/: the generator expressions
# resolve it at generation time.)
add_test(NAME threads.identical_output
         COMMAND ${CMAKE_COMMAND} -DSCENES=$<TARGET_FILE:fixpipe-scenes> -DHEIGHTPLOT=$<TARGET_FILE:heightplot>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/identical -P ${CMAKE_CURRENT_SOURCE_DIR}/run_thread_counts.cmake)
set_tests_properties(threads.identical_output PROPERTIES LABELS threads TIMEOUT 600)

add_executable(threads_multi_context multi_context.c)
target_link_libraries(threads_multi_context PRIVATE fixpipe Threads::Threads)
foreach(n 1 2 8)
  add_test(NAME threads.multi_context.${n} COMMAND threads_multi_context)
  set_tests_properties(threads.multi_context.${n} PROPERTIES LABELS threads TIMEOUT 300 ENVIRONMENT FIXPIPE_THREADS=${n})
endforeach()
