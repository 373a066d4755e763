# suspension::particles: method-independent particle machinery of the channel (box,
# lattice and walls, per-particle arrays, cell grid with spatial sort, Verlet list,
# deterministic threaded pair-force loop). Shared by PD (src/pd) and SPH (src/sph).
add_library(suspension_particles STATIC
  particle_arrays.cpp
  cell_grid.cpp
  verlet_list.cpp
  pair_forces.cpp
  channel_lattice.cpp
  thermal_motion.cpp
  checkpoint.cpp)
add_library(suspension::particles ALIAS suspension_particles)
target_include_directories(suspension_particles PUBLIC
  $<BUILD_INTERFACE:${SUSPENSION_INCLUDE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The engine libraries are not installed (cmake/README.md): suspension_common is a build-tree link.
target_link_libraries(suspension_particles PUBLIC OpenMP::OpenMP_CXX PRIVATE $<BUILD_INTERFACE:suspension_common>)
suspension_target_defaults(suspension_particles)
