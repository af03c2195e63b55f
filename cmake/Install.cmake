# Installation: `cmake --install build --prefix P` gives
#   P/lib/libfixpipe.so.<version> (SONAME libfixpipe.so.<major>) and its symlinks
#   P/include/GL/osmesa.h, P/include/GL/glu.h, P/include/fixpipe/*.hpp
#   P/lib/pkgconfig/fixpipe.pc                   (pkg-config fixpipe)
#   P/lib/cmake/fixpipe/fixpipe{Config,ConfigVersion,Targets}.cmake   (find_package(fixpipe))
#   P/bin/heightplot                             (finds the library through RUNPATH $ORIGIN/../lib)
# The exported target fixpipe::fixpipe carries only its include directory: its private link
# dependencies (threads, libm) are not part of a shared library's interface, and glm is header-only
# and used only inside, so consumers need neither glm nor any find_dependency().
include(CMakePackageConfigHelpers)

set(FIXPIPE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/fixpipe)

install(TARGETS fixpipe EXPORT fixpipeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")

install(EXPORT fixpipeTargets NAMESPACE fixpipe:: DESTINATION ${FIXPIPE_INSTALL_CMAKEDIR}
        FILE fixpipeTargets.cmake)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/fixpipeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/fixpipeConfig.cmake
                              INSTALL_DESTINATION ${FIXPIPE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/fixpipeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/fixpipeConfig.cmake ${PROJECT_BINARY_DIR}/fixpipeConfigVersion.cmake
        DESTINATION ${FIXPIPE_INSTALL_CMAKEDIR})

# pkg-config file, relocatable: the prefix is found from the .pc file's own location, so the tree
# can be installed with any --prefix (or moved) after configuring.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(FIXPIPE_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(FIXPIPE_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(FIXPIPE_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  # One "/.." per component of LIBDIR/pkgconfig (e.g. lib/pkgconfig -> ${pcfiledir}/../..).
  string(REGEX REPLACE "[^/]+" ".." _fixpipe_up "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
  set(FIXPIPE_PC_PREFIX "\${pcfiledir}/${_fixpipe_up}")
  set(FIXPIPE_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(FIXPIPE_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  unset(_fixpipe_up)
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/fixpipe.pc.in ${PROJECT_BINARY_DIR}/fixpipe.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/fixpipe.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(TARGET heightplot)
  install(TARGETS heightplot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
