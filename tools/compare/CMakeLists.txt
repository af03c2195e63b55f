# The Mesa cross-check (fixpipe issue 3): scene runners built from tests/scenes against fixpipe and
# against Mesa, the framebuffer capture library for --program, and fixpipe-compare itself.
# The runners are defined here (not in tests/scenes) so that fixpipe-compare also builds and installs
# with FIXPIPE_BUILD_TESTS=OFF; tests/scenes/CMakeLists.txt holds the ctest tests.

set(FIXPIPE_SCENES_DIR ${PROJECT_SOURCE_DIR}/tests/scenes)
set(FIXPIPE_SCENE_SOURCES
  ${FIXPIPE_SCENES_DIR}/scene_runner.c
  ${FIXPIPE_SCENES_DIR}/scene_list.c
  ${FIXPIPE_SCENES_DIR}/scenes_primitives.c
  ${FIXPIPE_SCENES_DIR}/scenes_pipeline.c
  ${FIXPIPE_SCENES_DIR}/scenes_lighting.c
  ${FIXPIPE_SCENES_DIR}/scenes_legacy.c
  ${FIXPIPE_SCENES_DIR}/scenes_shapes.c
  ${FIXPIPE_SCENES_DIR}/scenes_fragment.c
  ${FIXPIPE_SCENES_DIR}/scenes_texture.c)
# Scene tables leave trailing fields (stencil_bits) to their zero default on purpose.
set_source_files_properties(${FIXPIPE_SCENE_SOURCES} PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)

# fixpipe-scenes: the suite on fixpipe (our include/GL headers, libfixpipe for GL, GLU and OSMesa).
add_executable(fixpipe-scenes ${FIXPIPE_SCENE_SOURCES})
target_link_libraries(fixpipe-scenes PRIVATE fixpipe fixpipe_stb m)
target_compile_definitions(fixpipe-scenes PRIVATE _POSIX_C_SOURCE=200809L FIXPIPE_SCENES_FRAGMENT FIXPIPE_SCENES_TEXTURE)
set_target_properties(fixpipe-scenes PROPERTIES INSTALL_RPATH "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")

# fixpipe-scenes-mesa: the same sources on Mesa, compiled against the system's GL/osmesa.h and GL/glu.h
# (our include/ is not on its include path: it links Mesa's targets only).
set(FIXPIPE_HAVE_MESA_SCENES OFF)
if(OSMESA_FOUND)
  pkg_check_modules(FIXPIPE_MESA_GLU IMPORTED_TARGET glu)
  if(FIXPIPE_MESA_GLU_FOUND)
    add_executable(fixpipe-scenes-mesa ${FIXPIPE_SCENE_SOURCES})
    target_link_libraries(fixpipe-scenes-mesa PRIVATE PkgConfig::OSMESA PkgConfig::FIXPIPE_MESA_GLU fixpipe_stb m)
    target_compile_definitions(fixpipe-scenes-mesa PRIVATE _POSIX_C_SOURCE=200809L FIXPIPE_SCENES_FRAGMENT FIXPIPE_SCENES_TEXTURE)
    set(FIXPIPE_HAVE_MESA_SCENES ON)
  else()
    message(STATUS "Mesa GLU (pkg-config glu) not found: fixpipe-scenes-mesa is not built")
  endif()
endif()

# The LD_PRELOAD capture library for fixpipe-compare --program (links neither GL library).
add_library(fixpipe-capture MODULE capture_preload.c)
target_link_libraries(fixpipe-capture PRIVATE fixpipe_stb ${CMAKE_DL_LIBS})
target_compile_definitions(fixpipe-capture PRIVATE _GNU_SOURCE)
set_target_properties(fixpipe-capture PROPERTIES C_VISIBILITY_PRESET default OUTPUT_NAME fixpipe-capture PREFIX lib)

set(FIXPIPE_COMPARE_COMMON image.cpp metrics.cpp json.cpp process.cpp report.cpp)
add_executable(fixpipe-compare main.cpp ${FIXPIPE_COMPARE_COMMON})
target_link_libraries(fixpipe-compare PRIVATE fixpipe_stb)
if(FIXPIPE_HAVE_MESA_SCENES)
  set(FIXPIPE_COMPARE_MESA_RUNNER "$<TARGET_FILE:fixpipe-scenes-mesa>")
else()
  set(FIXPIPE_COMPARE_MESA_RUNNER "")
endif()
target_compile_definitions(fixpipe-compare PRIVATE
  FIXPIPE_COMPARE_FIXPIPE_SCENES="$<TARGET_FILE:fixpipe-scenes>"
  FIXPIPE_COMPARE_MESA_SCENES="${FIXPIPE_COMPARE_MESA_RUNNER}"
  FIXPIPE_COMPARE_REFERENCES="${PROJECT_SOURCE_DIR}/reference_images"
  FIXPIPE_COMPARE_CAPTURE_LIB="$<TARGET_FILE:fixpipe-capture>"
  FIXPIPE_COMPARE_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/include"
  FIXPIPE_COMPARE_LIB_DIR="$<TARGET_FILE_DIR:fixpipe>"
  FIXPIPE_COMPARE_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# Everything fixpipe-compare runs is built with it.
add_dependencies(fixpipe-compare fixpipe-scenes fixpipe-capture fixpipe)
if(FIXPIPE_HAVE_MESA_SCENES)
  add_dependencies(fixpipe-compare fixpipe-scenes-mesa)
endif()

install(TARGETS fixpipe-compare RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS fixpipe-scenes RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/fixpipe)
install(TARGETS fixpipe-capture LIBRARY DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/fixpipe)
if(FIXPIPE_HAVE_MESA_SCENES)
  install(TARGETS fixpipe-scenes-mesa RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/fixpipe)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reference_images/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fixpipe/reference_images
        FILES_MATCHING PATTERN "*.png" PATTERN "manifest.json")
