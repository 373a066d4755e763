# Packaging test: install the build tree into a temporary prefix, move the prefix (the
# package must be relocatable), then build and run, against the moved tree only,
#   - a tiny CMake project: find_package(suspension CONFIG REQUIRED), suspension::closure;
#   - a C program compiled with `pkg-config --cflags --libs suspension`;
#   - the installed `suspension` command.
# Needs the whole project built first (cmake --install installs every target).
add_test(NAME install_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_COMMAND}
          ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} ${CMAKE_CURRENT_SOURCE_DIR}
          $<CONFIG>)
set_tests_properties(install_package PROPERTIES
  LABELS "install;closure;no-sanitize"
  TIMEOUT 600)
