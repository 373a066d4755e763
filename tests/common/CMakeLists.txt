suspension_add_test(common_tests
  SOURCES test_atomic_file.cpp test_hdf5.cpp test_yaml_reader.cpp test_plot.cpp
  LIBRARIES suspension::common)

# Source rules a grep can check (no system( in libsuspension/src; the laws do not include
# the fit). Reads the sources only: no sanitizer concern.
add_test(NAME source_rules COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/source_rules.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(source_rules PROPERTIES LABELS common TIMEOUT 60)
