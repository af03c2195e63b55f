# Install test (label "install"): installs this build into a temporary prefix and uses it the way a
# downstream user would: pkg-config + cc, and find_package(fixpipe) from a separate CMake project.
# See run-install-test.sh for every check.
add_test(NAME install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-install-test.sh
                 --build-dir ${PROJECT_BINARY_DIR}
                 --source-dir ${CMAKE_CURRENT_SOURCE_DIR}
                 --cmake ${CMAKE_COMMAND}
                 --generator ${CMAKE_GENERATOR}
                 --c-compiler ${CMAKE_C_COMPILER}
                 --version ${PROJECT_VERSION}
                 --libdir ${CMAKE_INSTALL_LIBDIR})
set_tests_properties(install PROPERTIES LABELS install TIMEOUT 300)
