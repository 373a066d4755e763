# suspension::pd: the particle-dynamics method of the seed paper (§2.1): the spline pair
# force (6) of suspension::interactions as its fluid law, Berendsen strip thermostat, the
# PD channel simulation and its scene factory ("method: pd"). Builds on
# suspension::particles, suspension::rigid and suspension::engine.
add_library(suspension_pd STATIC
  strip_thermostat.cpp
  parameters.cpp
  parameter_table.cpp
  particle_dynamics.cpp
  scene.cpp)
add_library(suspension::pd ALIAS suspension_pd)
target_include_directories(suspension_pd PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# channel::register_method and ProfileBins live in suspension_engine (simulation.hpp);
# suspension_common (YAML, HDF5, errors) is internal: build tree only.
target_link_libraries(suspension_pd
  PUBLIC suspension_particles suspension_interactions suspension_rigid suspension_engine
  PRIVATE $<BUILD_INTERFACE:suspension_common>)
suspension_target_defaults(suspension_pd)
# The 4-lane pair loop (particles/pair_forces.hpp, packed_rows4) instantiated here is
# fully inlined; GCC's note that a 32-byte vector argument would change the ABI without
# AVX does not apply (no such call is emitted).
set_source_files_properties(particle_dynamics.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
