# heightplot: the book's chapter 2 height plot, a client of the public GL/GLU/OSMesa C API only.
#
#   heightplot_core   GL-free parts (dataset, sampling, camera maths, options, PNG output)
#   heightplot        + drawing and the off-screen context, linked to libfixpipe (installed)
#   heightplot-mesa   the same sources linked to Mesa's libOSMesa and libGLU instead, for
#                     comparisons; built when CMake finds libOSMesa, never installed
find_package(CLI11 CONFIG REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

# The public API header, alone in a folder of its own: adding all of include/ would put fixpipe's
# GL/glu.h and GL/osmesa.h in front of Mesa's for heightplot-mesa.
foreach(header heightplot.hpp trace.hpp trace.h)
  configure_file(${PROJECT_SOURCE_DIR}/include/fixpipe/${header} ${CMAKE_CURRENT_BINARY_DIR}/api/fixpipe/${header} COPYONLY)
endforeach()

add_library(heightplot_core STATIC dataset.cpp sampler.cpp normals.cpp colormap.cpp camera.cpp options.cpp
                                   png_writer.cpp loaders.cpp job.cpp)
target_include_directories(heightplot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/api)
target_link_libraries(heightplot_core PRIVATE fixpipe_stb CLI11::CLI11 PkgConfig::MUPARSER)

set(HEIGHTPLOT_GL_SOURCES main.cpp draw.cpp offscreen.cpp)

# Both programs land in build/bin, so that tools/dev and the tests find them at a fixed place.
add_executable(heightplot ${HEIGHTPLOT_GL_SOURCES})
target_link_libraries(heightplot PRIVATE heightplot_core fixpipe)
set_target_properties(heightplot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin
                                            INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

if(OSMESA_FOUND)
  pkg_check_modules(MESA_GLU IMPORTED_TARGET glu)
  if(MESA_GLU_FOUND)
    add_executable(heightplot-mesa ${HEIGHTPLOT_GL_SOURCES})
    target_link_libraries(heightplot-mesa PRIVATE heightplot_core PkgConfig::OSMESA PkgConfig::MESA_GLU)
    set_target_properties(heightplot-mesa PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  else()
    message(STATUS "Mesa's GLU (pkg-config glu) not found: heightplot-mesa is not built")
  endif()
endif()

# Tests: a PNG probe used by the CLI tests (size and the pixels of the Figure 2.1 picture), and
# unit tests of the GL-free parts.
if(FIXPIPE_BUILD_TESTS)
  add_executable(heightplot-png-probe tests/png_probe.cpp)
  target_link_libraries(heightplot-png-probe PRIVATE fixpipe_stb)
  add_executable(heightplot-png-compare tests/png_compare.cpp)
  target_link_libraries(heightplot-png-compare PRIVATE fixpipe_stb)
  find_package(doctest REQUIRED)
  add_executable(heightplot-unit-tests tests/heightplot_unit.cpp)
  target_link_libraries(heightplot-unit-tests PRIVATE heightplot_core fixpipe_stb doctest::doctest)
endif()

# The CLI tests (label "cli"), run against both builds of the program, and the unit tests. The top level calls
# enable_testing() only after add_subdirectory(src), and add_test() in a directory where testing is not
# yet enabled is silently dropped; so, unless testing is already on here, the tests are registered at
# the end of the top-level CMakeLists.txt (cmake_language DEFER), where it is.
function(heightplot_add_cli_tests source_dir binary_dir)
  add_test(NAME heightplot.unit COMMAND heightplot-unit-tests)
  set_tests_properties(heightplot.unit PROPERTIES LABELS "heightplot;unit")
  foreach(program heightplot heightplot-mesa)
    if(TARGET ${program})
      add_test(NAME ${program}.cli
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${program}>
                       -DPROBE=$<TARGET_FILE:heightplot-png-probe>
                       -DWORK=${binary_dir}/cli-test-${program}
                       -P ${source_dir}/tests/cli_test.cmake)
      set_tests_properties(${program}.cli PROPERTIES LABELS cli)
    endif()
  endforeach()
  if(TARGET heightplot-mesa)
    set_tests_properties(heightplot-mesa.cli PROPERTIES
                         ENVIRONMENT "GALLIUM_DRIVER=llvmpipe;GALLIUM_OVERRIDE_CPU_CAPS=sse4.1")
    # Every figure of chapter 2, fixpipe against Mesa at the default tolerance (label "heightplot").
    # A figure needing a GL feature fixpipe does not have yet goes in HEIGHTPLOT_DISABLED_FIGURES, with
    # the reason in a comment; its test stays registered, DISABLED.
    set(HEIGHTPLOT_DISABLED_FIGURES "")
    foreach(figure 2.1 2.2 2.3a 2.3b 2.5 2.6 2.7a 2.7b 2.7c 2.8 2.11)
      add_test(NAME heightplot.figure-${figure}
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:heightplot> -DMESA=$<TARGET_FILE:heightplot-mesa>
                       -DCOMPARE=$<TARGET_FILE:heightplot-png-compare> -DFIGURE=${figure}
                       -DWORK=${binary_dir}/figure-test-${figure} -P ${source_dir}/tests/figures_test.cmake)
      set_tests_properties(heightplot.figure-${figure} PROPERTIES LABELS "heightplot")
      if(figure IN_LIST HEIGHTPLOT_DISABLED_FIGURES)
        set_tests_properties(heightplot.figure-${figure} PROPERTIES DISABLED TRUE)
      endif()
    endforeach()
    # Other options, the same way: name, then the options separated by |.
    set(HEIGHTPLOT_COMPARISONS
      "colormap-flat-unlit|--colormap|rainbow|--no-lighting"
      "colormap-lit|--colormap|viridis|--shading|gouraud"
      "colormap-grid|--function|peaks|--samples|60x40|--colormap|coolwarm|--shading|gouraud|--grid"
      "texenv-decal|--texture|checker:4|--texenv|decal|--shading|gouraud"
      "texenv-blend|--texture|checker:4|--texenv|blend"
      "texenv-replace|--texture|checker:4|--texenv|replace"
      "additive|--alpha|0.5|--blend|additive|--grid|--shading|gouraud"
      "ortho|--ortho|--grid"
      "specular|--specular|0.8|--shininess|20|--shading|gouraud"
      "positional-light|--light|1,1,1,1|--shading|gouraud|--normals|area"
      "radial-saddle|--function|saddle|--sampling|radial:0.3,0.3|--samples|40|--shading|gouraud|--normals|area"
      "camera-fit|--eye|3,3,2|--viewport|fit|--aspect|2"
      "nan-holes|--function|sqrt(1-x*x-y*y)|--shading|gouraud|--normals|average|--grid")
    # A comparison needing a GL feature fixpipe does not have yet goes here, with the reason.
    set(HEIGHTPLOT_DISABLED_COMPARISONS "")
    foreach(entry IN LISTS HEIGHTPLOT_COMPARISONS)
      string(FIND "${entry}" "|" bar)
      string(SUBSTRING "${entry}" 0 ${bar} name)
      math(EXPR bar "${bar} + 1")
      string(SUBSTRING "${entry}" ${bar} -1 options)
      add_test(NAME heightplot.compare-${name}
               COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:heightplot> -DMESA=$<TARGET_FILE:heightplot-mesa>
                       -DCOMPARE=$<TARGET_FILE:heightplot-png-compare> -DFIGURE=${name} "-DARGS=${options}"
                       -DWORK=${binary_dir}/compare-test-${name} -P ${source_dir}/tests/figures_test.cmake)
      set_tests_properties(heightplot.compare-${name} PROPERTIES LABELS "heightplot")
      if(name IN_LIST HEIGHTPLOT_DISABLED_COMPARISONS)
        set_tests_properties(heightplot.compare-${name} PROPERTIES DISABLED TRUE)
      endif()
    endforeach()
  endif()
endfunction()

if(FIXPIPE_BUILD_TESTS)
  if(CMAKE_TESTING_ENABLED)
    heightplot_add_cli_tests(${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
  else()
    cmake_language(EVAL CODE "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL heightplot_add_cli_tests [[${CMAKE_CURRENT_SOURCE_DIR}]] [[${CMAKE_CURRENT_BINARY_DIR}]])")
  endif()
endif()
