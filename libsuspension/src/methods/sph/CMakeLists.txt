# suspension::sph: the smoothed-particle-hydrodynamics method of the seed paper (§2.2):
# Lucy kernel, Tait equation of state and Monaghan viscosity (9), the core potential,
# proppant discs coupled by (6), the equilibration procedure, the SPH channel simulation
# and its scene factory ("method: sph"). Builds on suspension::particles, suspension::rigid
# and the pair law (6) of suspension::interactions. README.md has the equations and the choices.
add_library(suspension_sph STATIC
  accumulator.cpp
  tait_equation_of_state.cpp
  viscosity_factor.cpp
  fluid_filling.cpp
  parameters.cpp
  parameter_table.cpp
  sph_simulation.cpp
  equilibration.cpp
  fixed_discs.cpp
  sph_checkpoint.cpp
  scene.cpp)
add_library(suspension::sph ALIAS suspension_sph)
set_target_properties(suspension_sph PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sph)
target_include_directories(suspension_sph PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# channel::register_method and ProfileBins live in suspension_engine (simulation.hpp);
# suspension_common is a build-tree link (cmake/README.md).
target_link_libraries(suspension_sph
  PUBLIC suspension_particles suspension_interactions suspension_rigid suspension_engine OpenMP::OpenMP_CXX
  PRIVATE $<BUILD_INTERFACE:suspension_common>)
suspension_target_defaults(suspension_sph)
# sqrt without the errno branch in the pair loops (arguments are sums of squares, never < 0).
target_compile_options(suspension_sph PRIVATE -fno-math-errno)
# The channel's four-pair passes (pair_loops.hpp, namespace lanes) are instantiated here.
set_source_files_properties(sph_simulation.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)

# Benchmark and stability scan (not tests; libsuspension/bench/sph, README.md "speed").
foreach(tool sph_throughput sph_timestep_scan)
  add_executable(${tool} ${PROJECT_SOURCE_DIR}/libsuspension/bench/sph/${tool}.cpp)
  target_link_libraries(${tool} PRIVATE suspension_sph $<TARGET_NAME_IF_EXISTS:suspension_run> suspension_common)
  suspension_target_defaults(${tool})
endforeach()
# sph_throughput measures SPH against PD on the same channel: it runs PD too (before issue 13
# it got PD through suspension_sph, which borrowed eq. (6) from it).
target_link_libraries(sph_throughput PRIVATE suspension_pd)
