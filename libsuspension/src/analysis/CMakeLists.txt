# suspension_analysis: statistics and measurement for PD, SPH and the campaign.
# Pure functions on series and tables, no simulation.  Static, position independent,
# installed with its headers; Eigen is used inside the sources only (header-only, so it is
# a build-time dependency and not part of the exported interface).
add_library(suspension_analysis STATIC
  distributions.cpp
  fft.cpp
  estimate.cpp
  blocking.cpp
  autocorrelation.cpp
  steady_state.cpp
  viscosity.cpp
  profile_fit.cpp
  ensemble.cpp
  run_time_scaling.cpp
  running_estimate.cpp)
add_library(suspension::analysis ALIAS suspension_analysis)
set_target_properties(suspension_analysis PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME analysis)
target_include_directories(suspension_analysis PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(suspension_analysis PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
suspension_target_defaults(suspension_analysis)

