# A downstream project using an installed fixpipe through its CMake package (install test, part b).
# Configured with -DCMAKE_PREFIX_PATH=<prefix>; builds the same OSMesa program as part a.
cmake_minimum_required(VERSION 3.25)
project(fixpipe_consumer LANGUAGES C)

find_package(fixpipe 0.1 REQUIRED)
if(NOT TARGET fixpipe::fixpipe)
  message(FATAL_ERROR "find_package(fixpipe) did not define fixpipe::fixpipe")
endif()

add_executable(consumer ${CMAKE_CURRENT_SOURCE_DIR}/../osmesa_pixels.c)
target_link_libraries(consumer PRIVATE fixpipe::fixpipe m)
