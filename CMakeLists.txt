cmake_minimum_required(VERSION 3.25)
project(fixpipe VERSION 0.1.0 DESCRIPTION "A software OpenGL 1.x fixed-function pipeline" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

option(FIXPIPE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(FIXPIPE_BUILD_TESTS "Build the test suite" ON)

# Warnings everywhere; -ffp-contract=off because Mesa's reference images are made without fused
# multiply-add (GALLIUM_OVERRIDE_CPU_CAPS=sse4.1) and bit-exact matching needs the same rounding.
add_compile_options(-Wall -Wextra -ffp-contract=off)
if(FIXPIPE_WERROR)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # the tracer's JSON output (src/trace) and its tests
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
add_library(fixpipe_stb INTERFACE)
target_include_directories(fixpipe_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})

# Mesa's libOSMesa, only for the cross-check programs: libfixpipe never links it.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
if(OSMESA_FOUND)
  message(STATUS "Mesa libOSMesa found: building the *-mesa comparison programs")
endif()

if(FIXPIPE_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(src)

if(FIXPIPE_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake OPTIONAL)

if(EXISTS ${PROJECT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
