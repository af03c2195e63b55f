# One folder per pipeline stage (see README "Architecture"). All stages compile into one object
# library; libfixpipe.so exports only the GL/GLU/OSMesa C entry points, the static archive gives the
# unit tests the C++ internals.
file(GLOB FIXPIPE_STAGE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/state/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/vertex/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/primitive/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/raster/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/fragment/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/framebuffer/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trace/*.cpp)

# The tracer's HTML stepper page, compiled in as bytes (re-generated when the template changes).
set(FIXPIPE_STEPPER_TEMPLATE ${CMAKE_CURRENT_SOURCE_DIR}/trace/stepper_template.html)
set(FIXPIPE_STEPPER_CPP ${CMAKE_CURRENT_BINARY_DIR}/stepper_html.cpp)
add_custom_command(OUTPUT ${FIXPIPE_STEPPER_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${FIXPIPE_STEPPER_TEMPLATE} -DOUTPUT=${FIXPIPE_STEPPER_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedStepper.cmake
  DEPENDS ${FIXPIPE_STEPPER_TEMPLATE} ${PROJECT_SOURCE_DIR}/cmake/EmbedStepper.cmake
  COMMENT "Embedding the HTML stepper template")
list(APPEND FIXPIPE_STAGE_SOURCES ${FIXPIPE_STEPPER_CPP})

add_library(fixpipe_core OBJECT ${FIXPIPE_STAGE_SOURCES})
target_include_directories(fixpipe_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(fixpipe_core PUBLIC glm::glm PRIVATE nlohmann_json::nlohmann_json fixpipe_stb)
target_compile_definitions(fixpipe_core PUBLIC GL_GLEXT_PROTOTYPES PRIVATE FIXPIPE_VERSION_STRING="${PROJECT_VERSION}")

add_library(fixpipe SHARED $<TARGET_OBJECTS:fixpipe_core>)
target_include_directories(fixpipe PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(fixpipe PRIVATE Threads::Threads m)
set_target_properties(fixpipe PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# Export exactly the GL, GLU and OSMesa entry points: -fvisibility=hidden does not reach the
# template instantiations libstdc++ declares with default visibility (shared_ptr internals).
target_link_options(fixpipe PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/fixpipe.map")
set_target_properties(fixpipe PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fixpipe.map)
add_library(fixpipe::fixpipe ALIAS fixpipe)

# The same objects as a static archive, for unit tests that reach into the stages.
add_library(fixpipe_internal STATIC $<TARGET_OBJECTS:fixpipe_core>)
target_link_libraries(fixpipe_internal PUBLIC fixpipe_core Threads::Threads m)

add_subdirectory(heightplot)

# Headless GLUT: a separate library written only against the OSMesa + GL C API.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/glut/CMakeLists.txt)
  add_subdirectory(glut)
endif()
