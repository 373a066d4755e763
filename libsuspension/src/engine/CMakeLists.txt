# suspension::engine: the channel system shared by PD and SPH, and the method interface
# the run driver sees (channel::Simulation, its value types and the method registry,
# simulation.hpp) (README.md).
suspension_engine_library(engine
  SOURCES channel_scale.cpp channel_system.cpp measurements.cpp health.cpp state_file.cpp
          registry.cpp profile_bins.cpp
  PUBLIC suspension_particles
         suspension_rigid
  PRIVATE $<BUILD_INTERFACE:suspension_common>)
