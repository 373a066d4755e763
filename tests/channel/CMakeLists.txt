# Tests of the channel run driver (src/channel) against a mock channel::Simulation with a
# known viscosity, relaxation and noise; and, with the PD engine, `suspension run` end to
# end (killed with SIGTERM and SIGKILL, then resumed).
suspension_add_test(channel_tests
  SOURCES mock_simulation.cpp test_support.cpp test_driver.cpp test_snapshots.cpp test_report.cpp
  LIBRARIES suspension::channel suspension::common
  LABELS channel
  TIMEOUT 120)
target_link_libraries(channel_tests PRIVATE hdf5::hdf5)
target_include_directories(channel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/libsuspension/src/channel)
