# SPH tests (src/sph): formulas, lattice density, conservation, dissipation, the shear
# wave, Poiseuille flow, equilibration, stability and blow-ups, checkpoints, scenes.
suspension_add_test(sph_kernel_tests SOURCES test_kernel.cpp
  LIBRARIES suspension::sph TIMEOUT 60)
suspension_add_test(sph_periodic_tests SOURCES test_periodic.cpp
  LIBRARIES suspension::sph suspension::common LABELS no-sanitize TIMEOUT 300)
suspension_add_test(sph_channel_tests SOURCES test_channel.cpp
  LIBRARIES suspension::sph suspension::common LABELS no-sanitize TIMEOUT 600)
suspension_add_test(sph_scene_tests SOURCES test_scene.cpp
  LIBRARIES suspension::sph suspension::channel suspension::common TIMEOUT 300)
