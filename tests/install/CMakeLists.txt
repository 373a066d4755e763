# Packaging test: install the build tree into a temporary prefix, move the prefix (the
# package must be relocatable), then build and run, against the moved tree only,
#   - a tiny CMake project: find_package(suspension CONFIG REQUIRED), suspension::closure;
#   - a C program compiled with `pkg-config --cflags --libs suspension`;
#   - the installed `suspension` command;
#   - the Python module `suspension` from the install tree (pytest, test_python.py), when built;
#   - a Fortran program built with `gfortran prog.f90 $(pkg-config --cflags --libs
#     suspension-fortran)`, when the Fortran module is built.
# Needs the whole project built first (cmake --install installs every target).
# no-sanitize: the sanitizer build's libraries need the ASan runtime first in the process;
# a python3 or a gfortran program that loads them without LD_PRELOAD=libasan.so aborts
# ("ASan runtime does not come first"), and with it the interpreter's own leaks are reported.
# The Release build of .ci/run runs this test; the C and C++ APIs are sanitized by
# closure_tests and closure_c_api_c.
add_test(NAME install_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh
          ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_COMMAND}
          ${CMAKE_C_COMPILER} ${CMAKE_CXX_COMPILER} ${CMAKE_CURRENT_SOURCE_DIR}
          $<CONFIG> "$<$<BOOL:${SUSPENSION_PYTHON}>:${Python_EXECUTABLE}>"
          "$<$<BOOL:${SUSPENSION_FORTRAN}>:${CMAKE_Fortran_COMPILER}>")
set_tests_properties(install_package PROPERTIES
  LABELS "install;closure;no-sanitize"
  TIMEOUT 600)
