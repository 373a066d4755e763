# Tests of the channel run driver (src/run) against a mock channel::Simulation with a
# known viscosity, relaxation and noise; and, with the PD engine, `suspension run` end to
# end (killed with SIGTERM and SIGKILL, then resumed).
suspension_add_test(channel_tests
  SOURCES mock_simulation.cpp test_support.cpp test_driver.cpp test_snapshots.cpp test_report.cpp
          test_disc_density.cpp
  LIBRARIES suspension::run suspension::common
  LABELS channel
  TIMEOUT 120)
target_link_libraries(channel_tests PRIVATE hdf5::hdf5)
target_include_directories(channel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/libsuspension/src/run)

# With the PD engine: the command end to end (it runs the `suspension` executable; a few
# seconds each without sanitizers, far more with them).
if(TARGET suspension_pd AND TARGET suspension)
  suspension_add_test(channel_pd_tests
    SOURCES test_support.cpp test_run_pd.cpp
    LIBRARIES suspension::common
    LABELS "channel;slow;no-sanitize"
    TIMEOUT 600)
  target_include_directories(channel_pd_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(channel_pd_tests PRIVATE hdf5::hdf5)
  target_compile_definitions(channel_pd_tests PRIVATE SUSPENSION_EXECUTABLE="$<TARGET_FILE:suspension>")
  add_dependencies(channel_pd_tests suspension)
endif()

# Bit-identity of the PD and SPH engines with the values recorded from commit 46380e3
# (issue 13): short runs through the library, checksums of series, profile and state.
if(TARGET suspension_pd AND TARGET suspension_sph)
  suspension_add_test(channel_engine_identity_tests
    SOURCES test_engine_identity.cpp
    LIBRARIES suspension_pd suspension_sph suspension_common
    LABELS channel
    TIMEOUT 300)
  target_link_libraries(channel_engine_identity_tests PRIVATE hdf5::hdf5)
endif()

# The parameter descriptions of PD, SPH, the run driver and the campaign (issue 13): the
# README tables match them, and every key reads, writes and rejects as described.
if(TARGET suspension_pd AND TARGET suspension_sph)
  suspension_add_test(parameter_table_tests
    SOURCES test_parameter_tables.cpp test_scene_key_tables.cpp
    LIBRARIES suspension_pd suspension_sph suspension_campaign suspension_common
    LABELS channel
    TIMEOUT 60)
  target_link_libraries(parameter_table_tests PRIVATE hdf5::hdf5)
  target_compile_definitions(parameter_table_tests PRIVATE SUSPENSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
