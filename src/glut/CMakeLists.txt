# Headless GLUT (fixpipe issue 7): libfixpipe-glut.so on libfixpipe, and, when Mesa's OSMesa is
# found, libfixpipe-glut-mesa.so from the same sources on Mesa's libOSMesa and libGLU (for the
# cross-check of GLUT programs). The sources use only the OSMesa + GL C API.
set(FIXPIPE_GLUT_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/glut.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/glut_fonts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/glut_shapes.cpp)

# A directory holding only GL/glut.h, for the Mesa build: it must see the system's GL/osmesa.h and
# GL/glu.h, not fixpipe's.
set(FIXPIPE_GLUT_MESA_INCLUDE ${CMAKE_CURRENT_BINARY_DIR}/mesa-include)
configure_file(${PROJECT_SOURCE_DIR}/include/GL/glut.h ${FIXPIPE_GLUT_MESA_INCLUDE}/GL/glut.h COPYONLY)

add_library(fixpipe-glut SHARED ${FIXPIPE_GLUT_SOURCES})
target_link_libraries(fixpipe-glut PUBLIC fixpipe PRIVATE fixpipe_stb)
set_target_properties(fixpipe-glut PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
add_library(fixpipe::glut ALIAS fixpipe-glut)
install(TARGETS fixpipe-glut LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

# pkg-config files, relocatable like fixpipe.pc (cmake/Install.cmake): prefix from the .pc location.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(FIXPIPE_GLUT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(FIXPIPE_GLUT_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(FIXPIPE_GLUT_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  string(REGEX REPLACE "[^/]+" ".." _fixpipe_glut_up "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  set(FIXPIPE_GLUT_PC_PREFIX "\${pcfiledir}/${_fixpipe_glut_up}")
  set(FIXPIPE_GLUT_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(FIXPIPE_GLUT_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  unset(_fixpipe_glut_up)
endif()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/fixpipe-glut.pc.in ${PROJECT_BINARY_DIR}/fixpipe-glut.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fixpipe-glut.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# (GL/glut.h itself is installed with the rest of include/ by cmake/Install.cmake.)

if(OSMESA_FOUND)
  pkg_check_modules(FIXPIPE_GLUT_MESA_GLU IMPORTED_TARGET glu)
  if(FIXPIPE_GLUT_MESA_GLU_FOUND)
    add_library(fixpipe-glut-mesa SHARED ${FIXPIPE_GLUT_SOURCES})
    target_include_directories(fixpipe-glut-mesa PUBLIC $<BUILD_INTERFACE:${FIXPIPE_GLUT_MESA_INCLUDE}>)
    target_link_libraries(fixpipe-glut-mesa PUBLIC PkgConfig::OSMESA PkgConfig::FIXPIPE_GLUT_MESA_GLU PRIVATE fixpipe_stb)
    set_target_properties(fixpipe-glut-mesa PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
    install(TARGETS fixpipe-glut-mesa LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    # Its own copy of GL/glut.h, so that -I for it does not also bring in fixpipe's GL headers.
    install(FILES ${PROJECT_SOURCE_DIR}/include/GL/glut.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fixpipe-glut-mesa/GL)
    configure_file(${CMAKE_CURRENT_SOURCE_DIR}/fixpipe-glut-mesa.pc.in ${PROJECT_BINARY_DIR}/fixpipe-glut-mesa.pc @ONLY)
    install(FILES ${PROJECT_BINARY_DIR}/fixpipe-glut-mesa.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  else()
    message(STATUS "Mesa GLU (pkg-config glu) not found: libfixpipe-glut-mesa is not built")
  endif()
endif()
