# Tests of suspension::analysis: estimators against series with known answers (AR(1)
# processes, exponential relaxation, noisy parabolas), coverage over many realizations.
suspension_add_test(analysis_tests
  SOURCES
    synthetic.cpp
    test_distributions.cpp
    test_blocking.cpp
    test_autocorrelation.cpp
    test_steady_state.cpp
    test_viscosity.cpp
    test_profile_fit.cpp
    test_ensemble.cpp
    test_run_time_scaling.cpp
    test_running_estimate.cpp
  LIBRARIES suspension::analysis
  LABELS analysis
  TIMEOUT 120)
target_include_directories(analysis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/libsuspension/src/analysis)
