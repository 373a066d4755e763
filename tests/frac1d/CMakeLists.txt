# frac1d tests: Nordgren (constants from the similarity ODE; frac1d against it, second order),
# uniform and stiff slurries, limited advection, balances, Carter leak-off, extreme cases and
# screen-out, scenes and result files, the bordered band solver. Release, one core: ~10 s for
# the two test executables (~8 s under ASan+UBSan), ~20 s for the command test, which alone
# is left out of the sanitizer build (label frac1d-no-sanitize).
suspension_add_test(frac1d_tests
  SOURCES test_nordgren.cpp test_proppant.cpp test_scene.cpp test_linear_solver.cpp
  LIBRARIES suspension::frac1d_io SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
            SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
  LABELS frac1d
  TIMEOUT 300)
target_include_directories(frac1d_tests PRIVATE ${PROJECT_SOURCE_DIR}/frac1d/src)

# frac1d's scene keys, described once (frac1d/src/scene_parameters.cpp, issue 13): the
# README's table of keys is generated from them (tests/channel/readme_table.hpp checks it;
# SUSPENSION_UPDATE_README=1 rewrites it), and each key reads, writes and rejects as described.
suspension_add_test(frac1d_scene_parameter_tests
  SOURCES test_scene_parameters.cpp
  LIBRARIES suspension::frac1d_io
  LABELS frac1d
  TIMEOUT 60)
target_compile_definitions(frac1d_scene_parameter_tests PRIVATE SUSPENSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

suspension_add_test(frac1d_extreme_tests
  SOURCES test_leakoff.cpp test_extreme.cpp test_front.cpp volume_reference.cpp
  LIBRARIES suspension::frac1d_io SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
            SUNDIALS::sunmatrixband_shared SUNDIALS::sunlinsolband_shared
  LABELS frac1d
  TIMEOUT 300)

# The independent reference of the pad-slurry case (issue 17): the fluid-volume coordinate
# solver's convergence study, which made frac1d/results/pad_slurry_volume_reference.txt
# (~8 s): frac1d_volume_reference frac1d/results/pad_slurry_volume_reference.txt
add_executable(frac1d_volume_reference volume_reference_main.cpp volume_reference.cpp)
target_link_libraries(frac1d_volume_reference PRIVATE suspension::frac1d_io SUNDIALS::cvode_shared
                      SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixband_shared
                      SUNDIALS::sunlinsolband_shared)
suspension_target_defaults(frac1d_volume_reference)

# The command: the default scene (every closure, plots), a scene file, bad input.
add_test(NAME frac1d_command
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/command_test.sh $<TARGET_FILE:frac1d>
          ${PROJECT_SOURCE_DIR}/frac1d/scenes ${CMAKE_CURRENT_BINARY_DIR}/command)
# One label that both `ctest -L frac1d` and `ctest -LE no-sanitize` match (labels are
# matched as regular expressions); kept a single label like the gtest ones: a list
# "a;b" does not survive gtest_discover_tests' PROPERTIES (tests/CMakeLists.txt).
set_tests_properties(frac1d_command PROPERTIES LABELS frac1d-no-sanitize TIMEOUT 300)
