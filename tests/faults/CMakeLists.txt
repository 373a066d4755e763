# Faults of the machine (issue 18): the real commands with writes made to fail by a
# file-size limit in a child process (test_faults.cpp). Seconds each in Release; the
# PD runs take minutes under the sanitizers, so they are not part of that build.
if(TARGET suspension AND TARGET frac1d AND TARGET suspension_pd)
  suspension_add_test(fault_tests
    SOURCES test_faults.cpp
    LIBRARIES suspension::common
    LABELS "faults;no-sanitize"
    TIMEOUT 300)
  target_link_libraries(fault_tests PRIVATE hdf5::hdf5)
  target_compile_definitions(fault_tests PRIVATE SUSPENSION_EXECUTABLE="$<TARGET_FILE:suspension>"
    FRAC1D_EXECUTABLE="$<TARGET_FILE:frac1d>")
  add_dependencies(fault_tests suspension frac1d)
endif()
