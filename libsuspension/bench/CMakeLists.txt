# Benchmarks (not tests): the PD engine against LAMMPS on the same system. See README.md.
add_executable(pd_throughput pd_throughput.cpp)
target_link_libraries(pd_throughput PRIVATE suspension_pd $<TARGET_NAME_IF_EXISTS:suspension_channel> suspension_common)
suspension_target_defaults(pd_throughput)
add_executable(pd_lammps_setup pd_lammps_setup.cpp)
target_link_libraries(pd_lammps_setup PRIVATE suspension_pd $<TARGET_NAME_IF_EXISTS:suspension_channel> suspension_common)
suspension_target_defaults(pd_lammps_setup)
