# Tests of the closure library (suspension::closure): laws and derivatives, regularisation,
# tabulated closures, the closure file, the C API, fits; the statistical Monte-Carlo tests
# separately (no-sanitize: ~10x slower under ASan); the commands; a C program.
suspension_add_test(closure_tests
  SOURCES test_laws.cpp test_laws_of_other_codes.cpp test_regularization.cpp test_tabulated.cpp test_closure_file.cpp
          test_c_api.cpp test_fit.cpp
  LIBRARIES suspension::closure suspension::common
  LABELS closure
  TIMEOUT 120)

suspension_add_test(closure_fit_statistics_tests
  SOURCES test_fit_statistics.cpp
  LIBRARIES suspension::closure
  LABELS "closure;no-sanitize"
  TIMEOUT 300)

# The C API from C (C11, -Wall -Wextra -Wpedantic).
add_executable(closure_c_api_c test_c_api_c.c)
target_link_libraries(closure_c_api_c PRIVATE suspension::closure m)
suspension_target_defaults(closure_c_api_c)
add_test(NAME closure_c_api_c COMMAND closure_c_api_c)
set_tests_properties(closure_c_api_c PROPERTIES LABELS closure TIMEOUT 30)

# The commands: `suspension closure eval|info|fit|plot` and `suspension demo` (its closure
# stages, and its frac1d stage against `frac1d run`).
add_test(NAME closure_commands
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/commands_test.sh $<TARGET_FILE:suspension>
          ${CMAKE_CURRENT_BINARY_DIR}/commands $<TARGET_FILE:frac1d>)
set_tests_properties(closure_commands PROPERTIES LABELS closure TIMEOUT 300)
# ClosureFile.WhereItHoldsDefaults loads every shipped tables/*-closure.yaml.
target_compile_definitions(closure_tests PRIVATE SUSPENSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
