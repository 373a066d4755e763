# suspension::interactions: the pair laws more than one method uses: eq. (6) of the seed
# paper (interactions::SplinePair: PD's fluid law, SPH's disc-fluid coupling) and its
# repulsive branch (RepulsivePair: the disc-disc contact of both methods). Value types for
# the pair loop of suspension::particles (particles/pair_forces.hpp). README.md.
suspension_engine_library(interactions
  SOURCES spline_pair.cpp
  PUBLIC suspension_particles
  PRIVATE $<BUILD_INTERFACE:suspension_common>)
