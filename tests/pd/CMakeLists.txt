# Tests of the PD engine: pair laws (6), neighbour structures, rigid discs, thermostat,
# whole-simulation conservation laws, determinism, checkpoints, scene errors.
# Tolerances and their reasons are stated next to each check.
set(pd_libs suspension_pd suspension_common $<TARGET_NAME_IF_EXISTS:suspension_run>)
suspension_add_test(pd_unit_tests
  SOURCES test_pair_laws.cpp test_neighbours.cpp test_rigid.cpp test_thermostat.cpp
  LIBRARIES ${pd_libs}
  TIMEOUT 120)
suspension_add_test(pd_simulation_tests
  SOURCES test_simulation.cpp test_scene.cpp
  LIBRARIES ${pd_libs}
  LABELS slow no-sanitize
  TIMEOUT 300)
# Simulated physics (issue 12): short PD runs through the channel driver, checked against
# the physics (hydrodynamic radius, eq. 5 against the profile, scaling 8).
if(TARGET suspension_run)
  suspension_add_test(pd_physics_tests
    SOURCES test_physics.cpp
    LIBRARIES ${pd_libs}
    LABELS slow no-sanitize
    TIMEOUT 600)
endif()
# test_neighbours.cpp instantiates the 4-lane pair loop (fully inlined; see src/methods/pd/CMakeLists.txt).
set_source_files_properties(test_neighbours.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
# The cluster-pair kernel (pair_kernel: cluster, issue 14): forces against the reference
# sum, conservation, determinism, every instruction-set build's bits, the scene key.
suspension_add_test(pd_cluster_tests
  SOURCES test_cluster_kernel.cpp
  LIBRARIES ${pd_libs}
  LABELS pd
  TIMEOUT 300)
set_source_files_properties(test_cluster_kernel.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
