# suspension::particles: method-independent particle machinery of the channel (box,
# lattice and walls, per-particle arrays, cell grid with spatial sort, Verlet list,
# deterministic threaded pair-force loop). Shared by PD (src/methods/pd) and SPH (src/methods/sph).
# The engine libraries are not installed (cmake/README.md): suspension_common is a build-tree link.
suspension_engine_library(particles
  SOURCES particle_arrays.cpp cell_grid.cpp verlet_list.cpp pair_forces.cpp cluster_pairs.cpp channel_lattice.cpp thermal_motion.cpp checkpoint.cpp
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE $<BUILD_INTERFACE:suspension_common>)
