# suspension::engine: the channel system shared by PD and SPH (README.md).
add_library(suspension_engine STATIC
  channel_scale.cpp
  channel_system.cpp
  measurements.cpp
  health.cpp
  state_file.cpp)
add_library(suspension::engine ALIAS suspension_engine)
target_include_directories(suspension_engine PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(suspension_engine
  PUBLIC suspension_particles suspension_rigid
  PRIVATE $<BUILD_INTERFACE:suspension_common>
          $<BUILD_INTERFACE:$<TARGET_NAME_IF_EXISTS:suspension_channel>>)
suspension_target_defaults(suspension_engine)
