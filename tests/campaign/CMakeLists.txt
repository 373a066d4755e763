# Tests of suspension::campaign: scenes and their errors, the table and its products from
# synthetic records, and tiny real PD campaigns (products, kill -9 and resume, the lock,
# failed runs, MPI ranks). The tiny campaigns take seconds (N = 400, a few thousand steps).
add_executable(campaign_runner campaign_runner.cpp)
target_link_libraries(campaign_runner PRIVATE suspension_campaign suspension_run)
suspension_target_defaults(campaign_runner)

suspension_add_test(campaign_unit_tests
  SOURCES test_scene.cpp test_table.cpp test_budget.cpp test_error_vs_cost.cpp
  LIBRARIES suspension_campaign suspension_common yaml-cpp
  LABELS campaign
  TIMEOUT 120)
target_compile_definitions(campaign_unit_tests PRIVATE SUSPENSION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Real PD runs: seconds in a Release build, minutes under AddressSanitizer.
suspension_add_test(campaign_run_tests
  SOURCES test_campaign.cpp
  LIBRARIES suspension_campaign suspension_common
  LABELS campaign no-sanitize
  TIMEOUT 240)
add_dependencies(campaign_run_tests campaign_runner)
target_compile_definitions(campaign_run_tests PRIVATE CAMPAIGN_RUNNER="$<TARGET_FILE:campaign_runner>")

if(SUSPENSION_CAMPAIGN_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  suspension_add_test(campaign_mpi_tests
    SOURCES test_mpi.cpp
    LIBRARIES suspension_campaign suspension_common
    LABELS campaign no-sanitize
    TIMEOUT 240)
  add_dependencies(campaign_mpi_tests campaign_runner)
  target_compile_definitions(campaign_mpi_tests PRIVATE CAMPAIGN_RUNNER="$<TARGET_FILE:campaign_runner>"
    MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
