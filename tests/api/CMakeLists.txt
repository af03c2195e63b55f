# C API conformance programs: plain C99 against <GL/osmesa.h>, <GL/gl.h> and <GL/glu.h> only.
#
# Each program is built against libfixpipe as <name>, and, when Mesa's OSMesa and GLU are installed,
# a second time against them as <name>-mesa, so that every expectation is also proven on Mesa (run
# with llvmpipe and the CPU capabilities the reference images use). Both builds use fixpipe's
# headers, which also checks that their constants match Mesa's binaries.
set(FIXPIPE_API_PROGRAMS api_end_to_end api_errors api_glu api_matrices api_select_feedback api_queries)

pkg_check_modules(GLU IMPORTED_TARGET glu)
set(FIXPIPE_MESA_TEST_ENV GALLIUM_DRIVER=llvmpipe GALLIUM_OVERRIDE_CPU_CAPS=sse4.1)

foreach(program IN LISTS FIXPIPE_API_PROGRAMS)
  add_executable(${program} ${program}.c)
  target_link_libraries(${program} PRIVATE fixpipe m)
  add_test(NAME ${program} COMMAND ${program})
  set_tests_properties(${program} PROPERTIES LABELS api TIMEOUT 120)

  if(OSMESA_FOUND AND GLU_FOUND)
    add_executable(${program}-mesa ${program}.c)
    target_include_directories(${program}-mesa PRIVATE ${PROJECT_SOURCE_DIR}/include)
    # Lets a program skip a check Mesa is known to get wrong (each such place says why).
    target_compile_definitions(${program}-mesa PRIVATE FIXPIPE_API_TEST_ON_MESA)
    target_link_libraries(${program}-mesa PRIVATE PkgConfig::GLU PkgConfig::OSMESA m)
    add_test(NAME ${program}-mesa COMMAND ${program}-mesa)
    set_tests_properties(${program}-mesa PROPERTIES LABELS "api;mesa" TIMEOUT 120
                                                    ENVIRONMENT "${FIXPIPE_MESA_TEST_ENV}")
  endif()
endforeach()

# fixpipe's GLU source (src/api/glu.cpp, entry points renamed to fp_glu*) against Mesa's libGLU, both
# on Mesa's GL: every matrix and projection must be bit-identical.
if(OSMESA_FOUND AND GLU_FOUND)
  add_executable(glu_vs_libglu glu_vs_libglu.c glu_renamed.cpp)
  target_include_directories(glu_vs_libglu PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(glu_vs_libglu PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(glu_vs_libglu PRIVATE PkgConfig::GLU PkgConfig::OSMESA m)
  add_test(NAME glu_vs_libglu COMMAND glu_vs_libglu)
  set_tests_properties(glu_vs_libglu PROPERTIES LABELS "api;mesa" TIMEOUT 120
                                                ENVIRONMENT "${FIXPIPE_MESA_TEST_ENV}")
endif()

# The full matrix path (GLU + GL matrix commands, as stored by GL) on fixpipe against Mesa, bit for
# bit: matrix_dump runs against each and the outputs must be identical.
add_executable(matrix_dump matrix_dump.c)
target_link_libraries(matrix_dump PRIVATE fixpipe m)
if(OSMESA_FOUND AND GLU_FOUND)
  add_executable(matrix_dump-mesa matrix_dump.c)
  target_include_directories(matrix_dump-mesa PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(matrix_dump-mesa PRIVATE PkgConfig::GLU PkgConfig::OSMESA m)
  add_test(NAME api_matrix_bits
           COMMAND ${CMAKE_COMMAND} -DOURS=$<TARGET_FILE:matrix_dump> -DMESA=$<TARGET_FILE:matrix_dump-mesa>
                   -DDUMP=${CMAKE_CURRENT_BINARY_DIR}/matrix_dump-mesa.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_dumps.cmake)
  set_tests_properties(api_matrix_bits PROPERTIES LABELS "api;mesa" TIMEOUT 120)
endif()
