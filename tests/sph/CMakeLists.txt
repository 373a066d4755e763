# SPH tests (src/methods/sph): formulas, lattice density, conservation, dissipation, the shear
# wave, Poiseuille flow, equilibration, stability and blow-ups, checkpoints, scenes.
suspension_add_test(sph_kernel_tests SOURCES test_kernel.cpp
  LIBRARIES suspension::sph TIMEOUT 60)
# The verification laboratory that only the tests use (support/: a doubly periodic SPH
# fluid, its box, the density picture of Fig. 2 right), moved out of the library (issue 13).
add_library(sph_test_support STATIC support/periodic_box.cpp support/periodic_fluid.cpp support/picture.cpp)
target_link_libraries(sph_test_support PUBLIC suspension::sph PRIVATE suspension::common)
target_include_directories(sph_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
suspension_target_defaults(sph_test_support)
suspension_add_test(sph_periodic_tests SOURCES test_periodic.cpp
  LIBRARIES sph_test_support suspension::sph suspension::common LABELS no-sanitize TIMEOUT 300)
suspension_add_test(sph_channel_tests SOURCES test_channel.cpp
  LIBRARIES sph_test_support suspension::sph suspension::common LABELS no-sanitize TIMEOUT 600)
target_include_directories(sph_periodic_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(sph_channel_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
suspension_add_test(sph_scene_tests SOURCES test_scene.cpp
  LIBRARIES suspension::sph suspension::run suspension::common TIMEOUT 300)
# solid_boundary: no-slip (issue 16): Poiseuille without slip, momentum balance, disc force
# and torque against brute-force pair sums; small systems, also run under the sanitizers.
suspension_add_test(sph_no_slip_tests SOURCES test_no_slip.cpp
  LIBRARIES suspension::sph suspension::common TIMEOUT 300)
# One disc in the no-slip Poiseuille channel (N = 80^2, ~10^4 steps): Jeffery's rate.
# no-sanitize: minutes under ASan for a number the Release run checks.
suspension_add_test(sph_no_slip_disc_tests SOURCES test_no_slip_disc.cpp
  LIBRARIES suspension::sph suspension::common LABELS no-sanitize TIMEOUT 600)
# fixed_discs: true (issue 16): a disc held at the centre of the no-slip channel (N = 40^2,
# ~7000 steps): held exactly, the momentum bookkeeping with its drag, the steady balance.
# no-sanitize: ~10 s Release, minutes under ASan; the bookkeeping is Release-checked.
suspension_add_test(sph_fixed_disc_tests SOURCES test_fixed_disc.cpp
  LIBRARIES suspension::sph suspension::common LABELS no-sanitize TIMEOUT 300)
# fluid_start: random (issue 16): the melted start's count, closest pair, disorder, seeds.
suspension_add_test(sph_fluid_start_tests SOURCES test_fluid_start.cpp
  LIBRARIES suspension::sph suspension::common TIMEOUT 120)
